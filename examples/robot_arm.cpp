// examples/robot_arm.cpp — forward kinematics of a 6-joint arm as a chain of screw motions.
//
// The arm: six revolute joints. In the zero configuration every link frame is parallel to
// the world frame; link i sits at the offset o_i from its parent and turns about its local
// axis a_i. Three ways to get the end-effector pose for joint angles θ1 … θ6:
//
// 1. The matrix chain (GLM), link by link:  T = Π_i translate(o_i) · rotate(θ_i, a_i) · translate(o_tool).
// 2. The dual quaternion chain of screws ("product of exponentials"): joint i is a rotation
//    about a fixed line of space — the joint's axis in the zero configuration, through the
//    point p_i = o_1 + … + o_i with direction a_i (Goldman §1.4.2):
//        S_i(θ) = T_p R T_p* = cos(θ/2) + sin(θ/2)(a_i + ε p_i × a_i)
//    and the pose is T = S_1(θ1) S_2(θ2) … S_6(θ6) · M, M = translation(p_tool) the home pose.
//    Composition reads as the book writes it: S_6 is applied first (Goldman §1.4.1). No link
//    frames are needed: the screws are fixed lines of the base frame.
// 3. The dual quaternion chain link by link, the exact analogue of 1:
//        T = Π_i translation(o_i) · rotation(θ_i, a_i) · translation(o_tool).
//
// The program prints the three end-effector poses for one configuration, the screw of that
// pose (Chasles, Goldman §1.4.3), the time of each chain over many random configurations, and
// exits 0 only when the three chains agree for every configuration.
#include <dualq/dualq.hpp>
#include <dualq/glm.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using vec = dualq::vec3<double>;
using dq = dualq::dual_quaternion<double>;
using angles = std::array<double, 6>;

struct joint {
  vec offset;  // o_i, from the parent joint (zero configuration)
  vec axis;    // a_i, unit, in the link frame (= world frame in the zero configuration)
};

// A UR-like arm (metres): base yaw, shoulder, elbow, three wrist joints.
const std::array<joint, 6> arm = {{
    {{0.00, 0.00, 0.00}, {0, 0, 1}},   // J1 base yaw
    {{0.00, 0.12, 0.40}, {0, 1, 0}},   // J2 shoulder
    {{0.00, -0.10, 0.50}, {0, 1, 0}},  // J3 elbow
    {{0.00, 0.00, 0.45}, {0, 0, 1}},   // J4 forearm roll
    {{0.00, 0.05, 0.10}, {0, 1, 0}},   // J5 wrist pitch
    {{0.00, 0.00, 0.08}, {0, 0, 1}},   // J6 flange roll
}};
const vec tool_offset{0.0, 0.0, 0.12};

glm::dmat4 matrix_chain(const angles& theta) {
  glm::dmat4 t(1.0);
  for (int i = 0; i < 6; ++i) {
    t = glm::translate(t, dualq::to_glm(arm[i].offset));
    t = glm::rotate(t, theta[i], dualq::to_glm(arm[i].axis));
  }
  return glm::translate(t, dualq::to_glm(tool_offset));
}

/// The six joint screws (fixed lines of the base frame) and the home pose M.
struct screw_chain {
  std::array<dualq::line<double>, 6> axes;
  dq home;
};

screw_chain make_screw_chain() {
  screw_chain c{};
  vec p = vec::zero();
  for (int i = 0; i < 6; ++i) {
    p += arm[i].offset;
    c.axes[i] = dualq::line<double>::from_point_direction(p, arm[i].axis);  // (a, p × a)
  }
  c.home = dq::translation(p + tool_offset);
  return c;
}

dq product_of_screws(const screw_chain& c, const angles& theta) {
  dq t = dq::identity();
  for (int i = 0; i < 6; ++i) t = t * dq::rotation(theta[i], c.axes[i]);  // Goldman §1.4.2
  return t * c.home;
}

dq link_chain(const angles& theta) {
  dq t = dq::identity();
  for (int i = 0; i < 6; ++i) t = t * dq::translation(arm[i].offset) * dq::rotation(theta[i], arm[i].axis);
  return t * dq::translation(tool_offset);
}

double max_difference(const dualq::mat4<double>& a, const glm::dmat4& b) {
  double d = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) d = std::max(d, std::fabs(a(r, c) - b[c][r]));
  return d;
}

void print_pose(const char* name, const dualq::mat4<double>& m) {
  std::printf("%-34s position (%8.5f, %8.5f, %8.5f)   rotation rows (%7.4f %7.4f %7.4f | %7.4f %7.4f %7.4f | %7.4f %7.4f %7.4f)\n",
              name, m(0, 3), m(1, 3), m(2, 3), m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1),
              m(2, 2));
}

}  // namespace

int main() {
  const screw_chain screws = make_screw_chain();
  const double pi = 3.14159265358979323846;

  // ---- one configuration, three chains -------------------------------------------------------
  const angles theta = {0.3, -0.8, 1.2, 0.5, -0.4, 1.0};
  const glm::dmat4 m = matrix_chain(theta);
  const dq poe = product_of_screws(screws, theta);
  const dq links = link_chain(theta);
  std::printf("joint angles (rad): %.2f %.2f %.2f %.2f %.2f %.2f\n\n", theta[0], theta[1], theta[2], theta[3],
              theta[4], theta[5]);
  print_pose("GLM matrix chain", dualq::from_glm(m));
  print_pose("dual quaternions, screws (PoE)", dualq::to_mat4(poe));
  print_pose("dual quaternions, link by link", dualq::to_mat4(links));
  std::printf("end effector as a dual quaternion: real [%.5f; %.5f, %.5f, %.5f]  dual [%.5f; %.5f, %.5f, %.5f]\n",
              poe.real.w, poe.real.x, poe.real.y, poe.real.z, poe.dual.w, poe.dual.x, poe.dual.y, poe.dual.z);
  const dualq::screw_parameters<double> s = dualq::to_screw(poe);  // Chasles (Goldman §1.4.3)
  const vec a = s.axis_point();
  std::printf(
      "the same pose as one screw: turn %.4f rad about the line through (%.4f, %.4f, %.4f) along "
      "(%.4f, %.4f, %.4f), slide %.4f\n\n",
      s.angle, a.x, a.y, a.z, s.axis.direction.x, s.axis.direction.y, s.axis.direction.z, s.distance);

  // ---- many configurations: agreement and timing ----------------------------------------------
  std::mt19937 random(20240601);
  std::uniform_real_distribution<double> angle(-pi, pi);
  const int count = 20000;
  std::vector<angles> configurations(count);
  for (angles& c : configurations)
    for (double& x : c) x = angle(random);

  double worst_poe = 0, worst_links = 0, worst_unit = 0;
  for (const angles& c : configurations) {
    const dq q = product_of_screws(screws, c);
    const glm::dmat4 reference = matrix_chain(c);
    worst_poe = std::max(worst_poe, max_difference(dualq::to_mat4(q), reference));
    worst_links = std::max(worst_links, max_difference(dualq::to_mat4(link_chain(c)), reference));
    worst_unit = std::max({worst_unit, std::fabs(dualq::dot(q.real, q.real) - 1), std::fabs(dualq::dot(q.real, q.dual))});
  }
  std::printf(
      "over %d random configurations: max |PoE - GLM| = %.1e, max |link chain - GLM| = %.1e, "
      "max unit defect = %.1e\n",
      count, worst_poe, worst_links, worst_unit);

  using clock = std::chrono::steady_clock;
  auto time_ns = [&](auto&& chain) {
    double checksum = 0;
    const auto start = clock::now();
    for (const angles& c : configurations) checksum += chain(c);
    const auto stop = clock::now();
    const double ns = std::chrono::duration<double, std::nano>(stop - start).count() / count;
    return std::array<double, 2>{ns, checksum};
  };
  const auto t_matrix = time_ns([](const angles& c) { return matrix_chain(c)[3][0]; });
  const auto t_poe = time_ns([&](const angles& c) { return product_of_screws(screws, c).dual.x; });
  const auto t_links = time_ns([](const angles& c) { return link_chain(c).dual.x; });
#ifdef NDEBUG
  const char* build = "optimized build";
#else
  const char* build = "debug build: compare ratios only, see docs/benchmarks.md for Release numbers";
#endif
  std::printf("time per forward kinematics (%s):\n", build);
  std::printf("  GLM matrix chain (6 translate + 6 rotate, 4x4 products): %8.1f ns\n", t_matrix[0]);
  std::printf("  dual quaternion screws (6 rotations about lines):        %8.1f ns\n", t_poe[0]);
  std::printf("  dual quaternion link chain:                              %8.1f ns\n", t_links[0]);
  std::printf("  (checksums %.3f %.3f %.3f)\n", t_matrix[1], t_poe[1], t_links[1]);

  // ---- self-check -------------------------------------------------------------------------------
  const double tol = 1e-13;  // ~30 roundings on entries of size ≤ 2 through a 7-factor chain
  const bool ok = max_difference(dualq::to_mat4(poe), m) < tol && worst_poe < tol && worst_links < tol &&
                  worst_unit < 64 * dualq::epsilon<double>;
  std::printf("self-check (the three chains agree within %.0e for every configuration): %s\n", tol,
              ok ? "passed" : "FAILED");
  return ok ? 0 : 1;
}
