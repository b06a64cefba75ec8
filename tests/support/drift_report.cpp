// tests/support/drift_report.cpp — the full drift experiment (Goldman §1.5.2):
// 10⁶ random small motions composed in float and double, renormalized never / every 1, 16,
// 256 steps, against a long double reference, beside the same chain of glm::mat4 products.
//
//   drift_report [steps = 1000000] [svg = docs/images/drift.svg]
//
// Prints the Markdown tables of docs/reliability.md to stdout and writes the SVG plot
// (running maximum of | |q0| − 1 | for the dual quaternions and of |RᵀR − I| for the GLM
// matrices, in units of ε of the type, against the number of steps, log–log).
#include "drift.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace drift = dualq::test::drift;

namespace {

const char* period_name(int period) {
  switch (period) {
    case 0: return "never";
    case 1: return "every step";
    case 16: return "every 16";
    default: return "every 256";
  }
}

void print_table(const char* type, double eps, const std::array<drift::series, 4>& dq,
                 const std::array<drift::series, 4>& matrices) {
  std::printf("\n#### %s (ε = %.3g)\n\n", type, eps);
  std::printf(
      "| renormalize | max \\| \\|q0\\| − 1 \\| | bound (5k+3)ε | max \\|q0·q1\\|/(1+\\|q1\\|) | bound (16k+4)ε | "
      "line \\|v·m\\|/\\|v\\|² | DQ point error | to_mat3 \\|RᵀR−I\\| | GLM \\|RᵀR−I\\| | GLM point error |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < dq.size(); ++i) {
    const drift::errors& e = dq[i].final;
    const drift::errors& g = matrices[i].final;
    const int k = dq[i].period;
    char unit_bound[32] = "—", orth_bound[32] = "—";
    if (k > 0) {
      std::snprintf(unit_bound, sizeof unit_bound, "%.2g", drift::unit_bound_in_epsilons(k) * eps);
      std::snprintf(orth_bound, sizeof orth_bound, "%.2g", drift::orthogonality_bound_in_epsilons(k) * eps);
    }
    std::printf("| %s | %.2g (%.0f ε) | %s | %.2g (%.0f ε) | %s | %.2g | %.2g | %.2g | %.2g | %.2g |\n", period_name(k),
                e.unit_error, e.unit_error / eps, unit_bound, e.dual_orthogonality, e.dual_orthogonality / eps,
                orth_bound, e.line_residual, e.point_error, e.matrix_orthogonality, g.matrix_orthogonality,
                g.point_error);
  }
}

// ---- SVG ----------------------------------------------------------------------------------

struct panel {
  double left, top, width, height;
  double x_min_log10, x_max_log10, y_min_log10, y_max_log10;
  double x(double step) const {
    return left + width * (std::log10(step) - x_min_log10) / (x_max_log10 - x_min_log10);
  }
  double y(double value) const {
    const double v = std::max(value, std::pow(10.0, y_min_log10));
    return top + height * (1 - (std::log10(v) - y_min_log10) / (y_max_log10 - y_min_log10));
  }
};

const char* colors[4] = {"#d62728", "#1f77b4", "#2ca02c", "#9467bd"};

void polyline(std::string& svg, const panel& p, const drift::series& s, double eps, bool matrix,
              const char* color, const char* dash) {
  svg += "<polyline fill='none' stroke='";
  svg += color;
  svg += "' stroke-width='1.8'";
  if (dash[0] != '\0') {
    svg += " stroke-dasharray='";
    svg += dash;
    svg += "'";
  }
  svg += " points='";
  char buf[64];
  for (const drift::sample& sample : s.samples) {
    const double value = (matrix ? sample.running.matrix_orthogonality : sample.running.unit_error) / eps;
    std::snprintf(buf, sizeof buf, "%.1f,%.1f ", p.x(static_cast<double>(sample.step)), p.y(value));
    svg += buf;
  }
  svg += "'/>\n";
}

void text(std::string& svg, double x, double y, const std::string& s, const char* anchor = "start", int size = 12) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "<text x='%.1f' y='%.1f' font-size='%d' text-anchor='%s'>", x, y, size, anchor);
  svg += buf;
  svg += s;
  svg += "</text>\n";
}

void draw_panel(std::string& svg, const panel& p, const char* title, double eps,
                const std::array<drift::series, 4>& dq, const std::array<drift::series, 4>& matrices) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "<rect x='%.1f' y='%.1f' width='%.1f' height='%.1f' fill='white' stroke='#444'/>\n",
                p.left, p.top, p.width, p.height);
  svg += buf;
  for (int e = static_cast<int>(p.x_min_log10); e <= static_cast<int>(p.x_max_log10); ++e) {
    const double x = p.x(std::pow(10.0, e));
    std::snprintf(buf, sizeof buf, "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#ddd'/>\n", x, p.top, x,
                  p.top + p.height);
    svg += buf;
    text(svg, x, p.top + p.height + 16, "10<tspan dy='-5' font-size='9'>" + std::to_string(e) + "</tspan>", "middle");
  }
  for (int e = static_cast<int>(p.y_min_log10); e <= static_cast<int>(p.y_max_log10); ++e) {
    const double y = p.y(std::pow(10.0, e));
    std::snprintf(buf, sizeof buf, "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='#ddd'/>\n", p.left, y,
                  p.left + p.width, y);
    svg += buf;
    text(svg, p.left - 6, y + 4, "10<tspan dy='-5' font-size='9'>" + std::to_string(e) + "</tspan>", "end");
  }
  // The derived bounds (5k + 3) ε of the renormalized chains, dotted in the chain's colour.
  for (std::size_t i = 1; i < dq.size(); ++i) {
    const double y = p.y(drift::unit_bound_in_epsilons(dq[i].period));
    std::snprintf(buf, sizeof buf,
                  "<line x1='%.1f' y1='%.1f' x2='%.1f' y2='%.1f' stroke='%s' stroke-width='1' stroke-dasharray='1,3'/>\n",
                  p.left, y, p.left + p.width, y, colors[i]);
    svg += buf;
  }
  for (std::size_t i = 0; i < dq.size(); ++i) {
    polyline(svg, p, matrices[i], eps, true, colors[i], "6,3");
    polyline(svg, p, dq[i], eps, false, colors[i], "");
  }
  text(svg, p.left + p.width / 2, p.top - 10, title, "middle", 14);
  text(svg, p.left + p.width / 2, p.top + p.height + 34, "steps composed", "middle");
}

std::string make_svg(const drift::result& r) {
  const double width = 980, height = 500;
  std::string svg;
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns='http://www.w3.org/2000/svg' width='%.0f' height='%.0f' viewBox='0 0 %.0f %.0f' "
                "font-family='sans-serif'>\n<rect width='100%%' height='100%%' fill='#fafafa'/>\n",
                width, height, width, height);
  svg += buf;
  const double x_max = std::log10(static_cast<double>(r.steps));
  const panel left{70, 40, 380, 320, 0, x_max, -1, 4};
  const panel right{540, 40, 380, 320, 0, x_max, -1, 4};
  draw_panel(svg, left, "float (ε = 1.2e-7)", static_cast<double>(dualq::epsilon<float>), r.dq_float, r.glm_float);
  draw_panel(svg, right, "double (ε = 2.2e-16)", static_cast<double>(dualq::epsilon<double>), r.dq_double, r.glm_double);
  svg += "<text x='22' y='200' font-size='12' text-anchor='middle' transform='rotate(-90 22 200)'>running max error / ε</text>\n";
  // Legend: one colour per renormalization period, one line style per representation.
  const double y = 432;
  for (std::size_t i = 0; i < drift::periods.size(); ++i) {
    const double x = 70 + 120.0 * static_cast<double>(i);
    std::snprintf(buf, sizeof buf, "<rect x='%.0f' y='%.0f' width='22' height='10' fill='%s'/>\n", x, y - 9, colors[i]);
    svg += buf;
    text(svg, x + 28, y, drift::periods[i] == 0 ? std::string("never") : "k = " + std::to_string(drift::periods[i]));
  }
  std::snprintf(buf, sizeof buf, "<line x1='560' y1='%.0f' x2='590' y2='%.0f' stroke='#333' stroke-width='2'/>\n", y - 4, y - 4);
  svg += buf;
  text(svg, 596, y, "dual quaternion: | |q0| − 1 |, renormalized every k steps");
  std::snprintf(buf, sizeof buf, "<line x1='560' y1='%.0f' x2='590' y2='%.0f' stroke='#333' stroke-width='2' stroke-dasharray='6,3'/>\n", y + 18, y + 18);
  svg += buf;
  text(svg, 596, y + 22, "glm mat4: |RᵀR − I|, Gram–Schmidt every k steps");
  text(svg, 70, 474, "Dotted: the derived bound (5k + 3) ε on | |q0| − 1 | for k = 1, 16, 256.", "start", 11);
  text(svg, 70, 490, "Random steps: angle ≤ 0.05 rad about a random axis, translation components ≤ 0.01; long double reference.",
       "start", 11);
  svg += "</svg>\n";
  return svg;
}

}  // namespace

int main(int argc, char** argv) {
  const long steps = argc > 1 ? std::atol(argv[1]) : 1000000L;
  const char* svg_path = argc > 2 ? argv[2] : "docs/images/drift.svg";
  const drift::result r = drift::run(steps, true);
  std::printf(
      "Drift after %ld random small motions (running maxima over the chain; point error of the probe "
      "point (1, −2, 0.5), final |t| = %.3g)\n",
      steps, r.dq_double[1].final.translation_size);
  print_table("float", static_cast<double>(dualq::epsilon<float>), r.dq_float, r.glm_float);
  print_table("double", static_cast<double>(dualq::epsilon<double>), r.dq_double, r.glm_double);
  std::FILE* f = std::fopen(svg_path, "w");
  if (f == nullptr) {
    std::fprintf(stderr, "drift_report: cannot write %s\n", svg_path);
    return 1;
  }
  const std::string svg = make_svg(r);
  std::fwrite(svg.data(), 1, svg.size(), f);
  std::fclose(f);
  std::printf("\nwrote %s\n", svg_path);
  return 0;
}
