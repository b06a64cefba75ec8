// tests/acceptance/klein_reference.cpp — prints the klein values pasted into tests/test_pga.cpp.
// Not built by CMake (it needs klein): klein at commit 21823fc (github.com/jeremyong/klein),
// its public/ directory on the include path, g++ 12.2:
//   g++ -std=c++17 -msse4.1 -I<klein>/public tests/acceptance/klein_reference.cpp && ./a.out
#include <klein/klein.hpp>
#include <cstdio>
using namespace kln;
void P(const char* n, plane x) { std::printf("%s plane e1..e3,e0: %.9g, %.9g, %.9g, %.9g\n", n, x.e1(), x.e2(), x.e3(), x.e0()); }
void P(const char* n, point x) { std::printf("%s point e032,e013,e021,e123: %.9g, %.9g, %.9g, %.9g\n", n, x.e032(), x.e013(), x.e021(), x.e123()); }
void P(const char* n, line x) { std::printf("%s line e01,e02,e03,e23,e31,e12: %.9g, %.9g, %.9g, %.9g, %.9g, %.9g\n", n, x.e01(), x.e02(), x.e03(), x.e23(), x.e31(), x.e12()); }
void P(const char* n, motor x) { std::printf("%s motor 1,e23,e31,e12,e01,e02,e03,e0123: %.9g, %.9g, %.9g, %.9g, %.9g, %.9g, %.9g, %.9g\n", n, x.scalar(), x.e23(), x.e31(), x.e12(), x.e01(), x.e02(), x.e03(), x.e0123()); }
int main() {
  plane a{1.f, 2.f, -1.f, 0.5f}, b{-0.5f, 1.f, 2.f, -1.5f}, c{0.3f, -1.f, 0.7f, 2.f};
  point p{1.f, -2.f, 0.5f}, q{-1.5f, 0.5f, 2.f};
  line l = p & q;
  line bv{0.3f, -0.2f, 0.5f, 1.f, 2.f, -1.f};
  P("a^b", a ^ b);
  P("a^b^c", (a ^ b) ^ c);
  std::printf("a^p e0123: %.9g\n", (a ^ p).e0123());
  P("p&q", p & q);
  P("p&bv", p & bv);
  std::printf("a|b: %.9g  l|bv: %.9g  p|q: %.9g\n", a | b, l | bv, p | q);
  P("a|l", a | l);
  P("l|a", l | a);
  P("p|a", p | a);
  P("a|p", a | p);
  P("l|p", l | p);
  P("p|l", p | l);
  P("a*b", a * b);
  P("a*p", a * p);
  P("p*a", p * a);
  P("l*bv", l * bv);
  motor ab = a * b;
  (void)ab;
  translator pq = p * q;
  std::printf("p*q translator e01,e02,e03: %.9g, %.9g, %.9g\n", pq.e01(), pq.e02(), pq.e03());
  motor m = rotor{1.1f, 1.f, -2.f, 0.5f} * translator{1.5f, 0.3f, -0.2f, 1.f};
  P("m", m);
  P("m(p)", m(p));
  P("m(a)", m(a));
  P("m(l)", m(l));
  direction dir{0.2f, -1.f, 0.4f};
  direction md = m(dir);
  std::printf("m(dir): %.9g, %.9g, %.9g\n", md.x(), md.y(), md.z());
  P("log m", log(m));
  P("exp log m", exp(log(m)));
  P("sqrt m", sqrt(m));
  P("exp bv", exp(bv));
  P("normalized bv", bv.normalized());
  motor m2{0.9f, 0.2f, -0.4f, 0.3f, 0.5f, -0.7f, 0.1f, 0.25f};
  P("normalized m2", m2.normalized());
  P("inverse m2", m2.inverse());
  P("inverse m", m.inverse());
  P("inverse a", a.inverse());
  point pw{2.f, -4.f, 1.f};
  (void)pw;
  point p2 = p;
  p2 *= 2.f;
  P("inverse 2p", p2.inverse());
  plane an = a.normalized();
  line ln = l.normalized();
  point pr{0.5f, 1.f, -1.f};
  P("project(pr, an)", project(pr, an));
  P("project(pr, ln)", project(pr, ln));
  P("project(ln... l, an)", project(l, an));
  P("project(a, pr)", project(a, pr));
  P("project(l, pr)", project(l, pr));
  P("project(a, ln)", project(a, ln));
  mat4x4 mm = m.as_mat4x4();
  float cols[16];
  for (int i = 0; i < 4; ++i) _mm_storeu_ps(cols + 4 * i, mm.cols[i]);
  std::printf("m.as_mat4x4 columns:");
  for (float x : cols) std::printf(" %.9g,", x);
  std::printf("\n");
  motor half{rotor{kln::pi, 0.f, 0.f, 1.f}};
  P("half turn", half);
  P("log half turn", log(half));
  P("sqrt half turn", sqrt(half));
  motor half_screw = translator{1.f, 0.f, 0.f, 1.f} * rotor{kln::pi, 0.f, 0.f, 1.f};
  P("half screw", half_screw);
  P("log half screw", log(half_screw));
  P("exp log half screw", exp(log(half_screw)));
  // Three quirks of klein 21823fc the test accounts for: line * line has its e23 and e12
  // coefficients exchanged (e23 * e31 prints −e23, the algebra gives −e12); direction{x, y, z}
  // normalizes; plane::normalized() divides e1, e2, e3 by |N| but keeps e0.
  line ex{0.f, 0.f, 0.f, 1.f, 0.f, 0.f}, ey{0.f, 0.f, 0.f, 0.f, 1.f, 0.f};
  P("e23*e31", ex * ey);
  P("normalized a", a.normalized());
  std::printf("direction{0.2, -1, 0.4}: %.9g, %.9g, %.9g\n", dir.x(), dir.y(), dir.z());
  mat4x4 m2m = m2.as_mat4x4();
  for (int i = 0; i < 4; ++i) _mm_storeu_ps(cols + 4 * i, m2m.cols[i]);
  std::printf("m2.as_mat4x4 columns:");
  for (float x : cols) std::printf(" %.9g,", x);
  std::printf("\n");
  P("m2(1, 2, 3)", m2(point{1.f, 2.f, 3.f}));
  motor screw{1.1f, 0.7f, l.normalized()};
  P("motor(1.1, 0.7, normalized p&q)", screw);
  rotor r{kln::pi * 0.5f, 0.f, 0.f, 1.f};
  P("rotor(pi/2, z)", motor{r});
  P("rotor(pi/2,z)(1,0,0)", r(point{1.f, 0.f, 0.f}));
}
