// bench/report.cpp — turns Google Benchmark CSV output into the dualq ÷ GLM ratio report.
//
//   bench_report [--md FILE] [--svg FILE] [--machine TEXT] [--compiler TEXT] [--flags TEXT]
//                [--command TEXT] [--repetitions N] [cases.list...] results.csv...
//
// A .list file (a binary's --benchmark_list_tests output, given before the CSVs) fixes the order
// of the cases in the tables to their registration order; the CSV of a run with random
// interleaving lists them in the order they happened to finish.
// Reads the CSV that the bench_* binaries print with --benchmark_format=csv (with
// repetitions and --benchmark_report_aggregates_only=true), keeps the *_median rows, and
// converts items_per_second into ns per item (an item is one product, point, blend, ...).
// Case names are "<family>/<type>/<side>_<variant>" (bench/support.hpp); every dualq_* row is
// divided by every glm_* row (and the copy_bound row) of the same family and type, since
// only ratios measured in one binary and one run count. Prints the tables to stdout, and
// writes docs/benchmarks.md and an SVG bar chart of the target ratios when asked to.
// Exit status: 0 when every case ran (targets may be missed: that is reported, not an
// error), 1 when a case failed its correctness check or the input could not be read.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct row {
  std::string family, type, variant;  // "compose_1024", "float", "dualq_batch"
  double ns_per_item = NAN;
  double cv = NAN;  // coefficient of variation of the repetitions (from the *_cv row)
  std::string error;
};

/// Splits one CSV line, honouring double quotes.
std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else quoted = !quoted;
    } else if (c == ',' && !quoted) {
      fields.emplace_back();
    } else {
      fields.back() += c;
    }
  }
  return fields;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// "a/b/c" → {a, b, c}
std::vector<std::string> split_name(const std::string& name) {
  std::vector<std::string> parts;
  std::stringstream in(name);
  for (std::string part; std::getline(in, part, '/');) parts.push_back(part);
  return parts;
}

struct results {
  std::vector<row> rows;  // in input order
  row* find(const std::string& family, const std::string& type, const std::string& variant) {
    for (auto& r : rows)
      if (r.family == family && r.type == type && r.variant == variant) return &r;
    return nullptr;
  }
  row& get(const std::string& family, const std::string& type, const std::string& variant) {
    if (row* r = find(family, type, variant)) return *r;
    row r;
    r.family = family;
    r.type = type;
    r.variant = variant;
    rows.push_back(r);
    return rows.back();
  }
};

bool read_csv(const std::string& path, results& out) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "bench_report: cannot read " << path << "\n";
    return false;
  }
  std::string line;
  if (ends_with(path, ".list")) {  // --benchmark_list_tests: the cases in registration order
    while (std::getline(in, line)) {
      const auto parts = split_name(line);
      if (parts.size() == 3) out.get(parts[0], parts[1], parts[2]);
    }
    return true;
  }
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    if (line.rfind("name,", 0) == 0) {
      header = split_csv(line);
      continue;
    }
    if (header.empty() || line.empty()) continue;
    const auto fields = split_csv(line);
    auto column = [&](const std::string& key) -> std::string {
      for (std::size_t i = 0; i < header.size() && i < fields.size(); ++i)
        if (header[i] == key) return fields[i];
      return "";
    };
    std::string name = column("name");
    std::string kind;
    for (const char* suffix : {"_median", "_mean", "_stddev", "_cv"})
      if (ends_with(name, suffix)) {
        kind = suffix;
        name.resize(name.size() - kind.size());
        break;
      }
    const auto parts = split_name(name);
    if (parts.size() != 3) continue;
    row& r = out.get(parts[0], parts[1], parts[2]);
    if (column("error_occurred") == "true") {
      r.error = column("error_message");
      continue;
    }
    if (kind == "_median" || kind.empty()) {
      const double rate = std::atof(column("items_per_second").c_str());
      if (rate > 0) r.ns_per_item = 1e9 / rate;
    } else if (kind == "_cv") {
      r.cv = std::atof(column("items_per_second").c_str());  // the CV of the rate, as a fraction
    }
  }
  return true;
}

bool is_baseline(const std::string& variant) { return variant.rfind("glm_", 0) == 0 || variant == "copy_bound"; }
bool is_dualq(const std::string& variant) { return variant.rfind("dualq_", 0) == 0; }

std::string format(const char* fmt, double value) {
  if (!std::isfinite(value)) return "–";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, value);
  return buffer;
}

/// One speed target: ratio(dualq variant ÷ baseline) ≤ bound, for float and double.
struct target {
  const char* family;
  const char* dualq;
  const char* baseline;
  double bound;
  const char* what;
  const char* why;  // the analysis printed next to a miss
};

const std::vector<target>& targets() {
  static const std::vector<target> list = {
      {"compose_1024", "dualq_batch", "glm_mat4", 0.45, "batch composition vs GLM mat4*mat4",
       "88 flops per product against 112, and the batch runs one SIMD instruction per flop for a whole "
       "register of lanes; a miss means the batch was not vectorized at full width (check -march)."},
      {"compose_1024", "dualq_batch", "glm_dualquat", 0.5, "batch composition vs GLM dualquat*dualquat",
       "GLM's product is the same 88 flops on 4-wide quaternions with shuffles; the batch needs none. A miss "
       "points at the register width (AVX2: 8 floats / 4 doubles per instruction) or at load/store ports."},
      {"chain_16", "dualq_scalar", "glm_mat4", 0.7, "dependent 16-chain vs GLM mat4 chain",
       "A chain is latency-bound: each product waits for the previous one. operator* runs on vector "
       "registers (float: SSE, double: AVX; docs/dual_quaternion.md): the left factor's four "
       "components broadcast with their signs, three lane permutations of the right factor, four "
       "multiply-adds for the real part and the dual part p0 q1 + p1 q0 summed in pairs, so "
       "neither a chain q <- f q nor p <- p f waits for more than four multiply-adds per product. "
       "The scalar product (two 4-term sums plus an add, about 5 dependent latencies and 56 "
       "scalar operations) stayed at ~1.0 here. A miss means the vector product is not compiled "
       "in (double needs AVX: -march=native) or GLM's code placement moved (its double mat4 chain "
       "has varied between 7.1 and 8.5 ns per product)."},
      {"apply_4096", "dualq_batch", "glm_affine3x4", 1.0, "points in cache vs GLM affine 3x4",
       "transform_points converts the motion once to the same 3x4 form: 9 mul + 9 add per point on both "
       "sides; the difference is the stride-3 layout. Since the last report float moves 8 packed points "
       "per step in AVX registers, regrouped by shuffles inside 128-bit blocks (two SHUFPS per coordinate "
       "each way), where GCC's vectorization of the plain loop (GLM's too) spent more on its shuffles: "
       "on this AMD Zen 3 1.00-1.10 -> 0.82-0.87 (float 0.87 on the Xeon of an earlier report). Double "
       "keeps the plain loop, vectorized by GCC as GLM's is, and sits at 1.00-1.01: the two loops are "
       "the same work, and a miss there is noise. Measured and not kept: a 4-double packed step "
       "(three registers regrouped by two-input lane-crossing shuffles), 1.03 -> 1.25 in paired "
       "runs: g++ 12 lowers those shuffles to long sequences."},
      {"apply_1M", "dualq_batch", "copy_bound", 1.1, "1 M points vs the streaming bound (copy loop)",
       "At 24 MiB (float) of traffic per pass the loop is memory-bound; a miss beyond 10 % means the "
       "arithmetic no longer hides under the memory traffic (float 0.99 on the Xeon of an earlier report, "
       "1.00-1.21 across runs on this AMD Zen 3 before the 8-point step of apply_4096, about 1.04 with it)."},
      {"sclerp_256", "dualq_sclerp", "glm_matrix_route", 0.5, "ScLERP vs the matrix route",
       "What is left is one dependent chain per call, not overhead: the two is_unit checks of the "
       "precondition, the sign test, the relative motion (a vector product), |vec q0| (a square "
       "root), the first-quadrant atan2 (a division and a polynomial), sin/cos (polynomials), the "
       "closed-form power and the final product: about 150 cycles of latency and ~250 "
       "instructions, so the out-of-order window overlaps fewer than two calls; 0.5 needs several "
       "interpolations per instruction, which is the batch (next row, whose staging across chunks "
       "a caller's loop of scalar calls cannot do). On the Xeon of the last "
       "report float ~0.8, double ~0.7; on this AMD Zen 3 0.85-1.02 across runs. Measured: the two is_unit "
       "checks are 15 % of the time (0.90 -> 0.76 without them; kept, since sclerp checks its "
       "precondition in every build). Measured before and not kept: branch-free sign rule and "
       "nearer end (15 % slower: the 256 repeating inputs are learned by the predictor), bit-mask "
       "selects in the scalar kernels (35 % slower), one fused reciprocal for atan2 and 1/r, "
       "and the batch's relative motion from a* b with the sign rule and the nearer end applied "
       "after the product (5 % slower in the scalar code, whose choices are predicted branches)."},
      {"sclerp_256", "dualq_batch", "glm_matrix_route", 0.2, "batch ScLERP vs the matrix route",
       "Per chunk of lanes (one register) the batch runs one dependency chain as long as a scalar "
       "call's: the relative motion a* b, a vector square root, the first-quadrant atan2 (a "
       "vector division, a 12-term polynomial for double), sin/cos and the final product. The "
       "batch runs it in three stages, each for every chunk of the batch before the next, so "
       "that the processor overlaps two chunks' chains (one whole chunk after another outnumbered "
       "its reorder window), and the sign rule and the nearer end are exact sign flips of a* b "
       "rather than selections ahead of the product: on this AMD Zen 3 double 0.28 -> 0.17, "
       "float 0.18 -> 0.10 (the Xeon of an earlier report had double at 0.196-0.204 before it)."},
      {"blend2_256", "dualq_blend", "glm_dualquat", 1.0, "2-motion blend vs GLM dualquat DLB",
       "Each blend is one dependent chain: the dominant-influence search (written as selects; g++ 12 "
       "branches on its comparison, as GLM's DLB does, and the benchmark's repeating data teaches "
       "the predictor both), the reference loaded by that index, the sign tests and sums on vector "
       "registers, then the renormalization of both unit conditions (three sums, the range check "
       "that keeps every finite input exact, a square root, the divisions for 1/|q0| and "
       "(q0.q1)/|q0|^2) where GLM's DLB restores |q0| = 1 only. Since the last report: the sum "
       "starts from the dominant term, whose alignment (its own |q0|^2) is no longer computed, the "
       "other inputs indexed around it by arithmetic and their loop unrolled; the sign tests stay on "
       "the register where a blend instruction exists (a vector compare and blend instead of a scalar "
       "extraction and select; with SSE2 alone, whose vector select is three logic operations, the "
       "scalar select stays, measured faster there); the fast path no longer tests "
       "for zero weights (a zero-weight input adds an exact zero when finite, and a non-finite one "
       "fails the range check and goes to try_blend's path, which skips it); and the float "
       "renormalization divides by two 4-lane divisions, so that k waits only for |q0|^2 (the joined "
       "8-lane quotient lengthened the chain that limits the loop). In paired runs on this AMD Zen 3: "
       "float 0.95-1.04 -> 0.84-0.86, double 1.12-1.21 -> 0.91-0.92. Earlier: the renormalized sum returned directly (not through try_blend's "
       "std::optional, which GCC copied through memory), the sums handed over in registers, the "
       "square root without std::sqrt's errno test and the range check by one MOVMSKPS. Measured "
       "and not kept: the dominant index chosen by an integer mask, which cannot become a branch "
       "(1.04 -> 1.26: the load of the reference then waits for the comparison)."},
      {"blend4_256", "dualq_blend", "glm_dualquat", 1.0, "4-motion blend vs GLM dualquat DLB",
       "As for 2 motions; with 4 inputs the fixed costs (the dominant search, the checked "
       "renormalization) are shared by more work, and the zero-weight tests the fast path dropped "
       "were three per blend. In paired runs on this AMD Zen 3: float 0.97-0.98 -> 0.79-0.82, double 1.07-1.09 -> 0.89-0.91."},
      {"from_mat4_1024", "dualq_from_mat4", "glm_dualquat_cast", 2.0, "checked from_mat4 vs GLM dualquat_cast",
       "from_mat4 (the asserting form; try_from_mat4 costs the same) checks rigidity in every build "
       "(is_rigid: |c0|^2 - 1, |c1|^2 - 1, c0.c1, c0 x c1 - c2, the bottom row, every entry "
       "finite) on the four columns as 4-lane vectors, then converts by Shepperd's row on "
       "vectors. Without the check the same loop is 1.02 (float) and 1.12 (double) x GLM: the "
       "check is the difference, about 6 ns in float and 9 ns in double on this AMD Zen 3 "
       "(about 55 vector instructions, more than the conversion itself). Since the "
       "last report: a failed check chooses the identity matrix as the input, out of line, instead "
       "of choosing between two converted results (GCC merged those through the stack: the "
       "checked double loop was 2.55-3.1, and 2.1 with the same check and conversion assigned "
       "in each branch), and the converted motion is stored as two halves for float and as one "
       "8-lane value for double (each measured faster): float 2.66 -> 1.8, double 3.0 -> 2.1. "
       "Lane 3 of the double dot-product terms is now cleared by one bitwise and (g++ 12 made "
       "three instructions of the shuffle with a zero vector; 2-3 %, near the noise). Measured and "
       "not kept: the mask by movmskpd (within 2 %); is_rigid in scalar code for double (2.9: slower)."},
      {"from_mat4_1024", "dualq_from_rigid_mat4", "glm_dualquat_cast", 1.0, "unchecked from_rigid_mat4 vs GLM dualquat_cast",
       "The unchecked path takes Shepperd's row as GLM does, scaled by 1/(2 sqrt(K_kk)) (one square "
       "root of the diagonal entry, no dot product: unit to the orthonormality of R, which the "
       "caller vouches for), with the representative of scalar part >= 0, on 4-lane vectors. A "
       "branch-free row select measured 40-80 % slower (the repeated data teaches the predictor "
       "both libraries' branches)."},
      {"normalize_1024", "dualq_scalar", "glm_normalize", 1.0, "normalize (both conditions) vs glm::normalize",
       "dualq restores |q0| = 1 and q0.q1 = 0 behind the range check that keeps every finite input "
       "exact: |q0|^2, |q1|^2 and q0.q1 summed by lane permutations on the registers, one pair "
       "of vector compares, one square root and one division of two (double) or eight (float) "
       "lanes for 1/|q0| and (q0.q1)/|q0|^2, each correctly rounded, then both parts scaled by "
       "the same 1/|q0|; GLM restores only the first and checks nothing (one dot product, one "
       "square root, one 8-lane division). A loop of renormalizations is limited by each one's "
       "chain (the sums, the square root, a division, the products), which the reorder window "
       "overlaps for only a few iterations; dualq's chain is as long as GLM's plus the "
       "orthogonalization's product, and its loop has 40 instructions to GLM's 28. Since the last "
       "report the float path divides by two 4-lane divisions (1/|q0| after the square root, "
       "(q0.q1)/|q0|^2 already after the sum) instead of one 8-lane division of joined operands, "
       "whose join and split lengthened the chain: float 1.40-1.42 -> 1.33 in paired runs. Earlier: "
       "normalize returned directly instead of through try_normalize's std::optional (GCC copied "
       "it through memory: float 2.05 -> 1.6-1.9, double 2.52 -> 1.05-1.15), the square root without "
       "std::sqrt's errno test and the range check by one MOVMSKPS/VMOVMSKPD (float ~1.62 -> ~1.45, "
       "double ~1.12 -> ~1.04). Measured and not kept: dividing the two parts by |q0| and by "
       "|q0|^2 |q0| (float 1.3: different rounded divisors for the two parts made a chain "
       "renormalized at every step drift ten times faster, tests/test_drift.cpp); two scalar "
       "divisions for double (1.05 -> 1.14: the double loop is limited by the divider); q-hat "
       "loaded as one 32-byte value for float (two instructions fewer, no faster)."},
      {"normalize_1024", "dualq_batch", "glm_normalize", 1.0, "batch normalize (both conditions) vs glm::normalize",
       "The batch computes the square roots with one vector instruction per register of lanes."},
      {"skin_10k", "dualq_dqs_simd", "dualq_lbs_simd", 1.0, "DQS SIMD vs dualq SIMD LBS, 10k vertices in cache",
       "Both kernels share the vertex I/O (weights, joint offsets, positions and normals in and out: about half "
       "the time); per influence DQS transposes 8 floats per lane and adds a sign test, LBS blends 12 floats per "
       "vertex without transposes, and DQS normalizes and rotates (about 60 more operations per 8 vertices). "
       "The two land within about 10% of each other: with AVX2 (8 lanes) DQS is ~5% slower, with AVX-512 (16 "
       "lanes: the per-slot transposes are per group, LBS's blend per vertex) ~5-10% faster; a miss is noise on "
       "the shared machine or a build without AVX-512. On this AMD Zen 3 (AVX2) 0.94-1.12 across runs "
       "(the code is unchanged since the Xeon of the last report, 0.92-0.93 with AVX-512). Measured and not "
       "kept: with AVX2, the signs from the transposed real parts only, each lane's sum of whole 8-float "
       "entries (as LBS blends its rows) and one transpose of the sums (1.12: slower); two groups in "
       "flight (the next group's weights, offsets and dominant real parts prepared before the current "
       "group is blended, so that the reorder window overlaps that chain of dependent loads): 1.04 -> "
       "0.99-1.04 in paired runs, within the noise, not kept."},
      {"skin_1M", "dualq_dqs_simd", "dualq_lbs_simd", 1.0, "DQS SIMD vs dualq SIMD LBS, 1M vertices streamed",
       "As for skin_10k; streaming adds the same memory traffic to both (DQS reads 32-byte palette entries, LBS "
       "48-byte ones, both from cache)."},
      {"skin_10k", "dualq_dqs_simd", "glm_dualquat_dlb", 0.3, "DQS SIMD vs GLM dualquat DLB, 10k vertices",
       "GLM's loop is scalar per vertex: four dualquat sums, glm::normalize (one square root, eight divisions) "
       "and dualquat * vec3."},
      {"skin_1M", "dualq_dqs_simd", "glm_dualquat_dlb", 0.3, "DQS SIMD vs GLM dualquat DLB, 1M vertices",
       "As for skin_10k."},
  };
  return list;
}

struct options {
  std::string md, svg, machine, compiler, flags, command;
  int repetitions = 0;
  std::vector<std::string> inputs;
};

/// The markdown tables: every row with its ratios, then the targets.
std::string tables(results& res, bool& any_error) {
  std::ostringstream out;
  out << "| family | type | case | ns/item | cv | ratios (dualq ÷ baseline) |\n";
  out << "| --- | --- | --- | ---: | ---: | --- |\n";
  for (const auto& r : res.rows) {
    std::string ratios;
    if (is_dualq(r.variant))
      for (const auto& b : res.rows)
        if (b.family == r.family && b.type == r.type && is_baseline(b.variant) && std::isfinite(b.ns_per_item)) {
          if (!ratios.empty()) ratios += ", ";
          ratios += format("%.2f", r.ns_per_item / b.ns_per_item) + " × " + b.variant;
        }
    if (!r.error.empty()) {
      ratios = "**FAILED: " + r.error + "**";
      any_error = true;
    }
    out << "| " << r.family << " | " << r.type << " | " << r.variant << " | " << format("%.3f", r.ns_per_item)
        << " | " << format("%.1f%%", 100 * r.cv) << " | " << ratios << " |\n";
  }
  return out.str();
}

struct target_result {
  const target* t;
  std::string type;
  double ratio;
};

std::vector<target_result> evaluate(results& res) {
  std::vector<target_result> out;
  for (const auto& t : targets())
    for (const char* type : {"float", "double"}) {
      const row* d = res.find(t.family, type, t.dualq);
      const row* b = res.find(t.family, type, t.baseline);
      if (!d && !b && std::string(t.family).rfind("skin_", 0) == 0) continue;  // the skinning cases are float only
      const double ratio = d && b && d->error.empty() && b->error.empty() ? d->ns_per_item / b->ns_per_item : NAN;
      out.push_back({&t, type, ratio});
    }
  return out;
}

std::string target_table(const std::vector<target_result>& results) {
  std::ostringstream out;
  out << "| target | type | dualq ÷ baseline | bound | verdict |\n| --- | --- | ---: | ---: | --- |\n";
  for (const auto& r : results) {
    std::string verdict;
    if (!std::isfinite(r.ratio)) verdict = "not measured";
    else if (r.ratio <= r.t->bound) verdict = "met";
    else verdict = "missed by " + format("%.0f%%", 100 * (r.ratio / r.t->bound - 1));
    out << "| " << r.t->what << " (`" << r.t->family << "`: `" << r.t->dualq << "` ÷ `" << r.t->baseline << "`) | "
        << r.type << " | " << format("%.2f", r.ratio) << " | ≤ " << format("%.2f", r.t->bound) << " | " << verdict << " |\n";
  }
  return out.str();
}

std::string misses(const std::vector<target_result>& results) {
  std::ostringstream out;
  const target* last = nullptr;
  for (const auto& r : results) {
    if (!(std::isfinite(r.ratio) && r.ratio > r.t->bound) || r.t == last) continue;
    last = r.t;
    out << "- **" << r.t->what << "** (" << r.type << (r.type == "float" ? " and possibly double" : "")
        << ": " << format("%.2f", r.ratio) << " against ≤ " << format("%.2f", r.t->bound) << "). " << r.t->why << "\n";
  }
  return out.str().empty() ? "Every target was met in this run.\n" : out.str();
}

/// A horizontal bar chart of the target ratios with each bound marked.
std::string svg_chart(const std::vector<target_result>& results) {
  const double left = 430, width = 380, bar = 16, gap = 6, top = 40;
  double max_ratio = 1.5;
  for (const auto& r : results)
    if (std::isfinite(r.ratio)) max_ratio = std::max(max_ratio, r.ratio * 1.05);
  max_ratio = std::min(max_ratio, 4.0);
  const double height = top + results.size() * (bar + gap) + 40;
  auto x_of = [&](double ratio) { return left + width * std::min(ratio, max_ratio) / max_ratio; };
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << left + width + 70 << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  out << "<text x=\"10\" y=\"22\" font-size=\"15\" font-weight=\"bold\">dualq ÷ baseline (median ns per item; "
         "shorter is faster; | marks the target)</text>\n";
  for (double tick = 0; tick <= max_ratio + 1e-9; tick += 0.5) {
    out << "<line x1=\"" << x_of(tick) << "\" y1=\"" << top - 6 << "\" x2=\"" << x_of(tick) << "\" y2=\""
        << height - 30 << "\" stroke=\"#ddd\"/>\n";
    out << "<text x=\"" << x_of(tick) << "\" y=\"" << height - 14 << "\" text-anchor=\"middle\">" << format("%.1f", tick)
        << "</text>\n";
  }
  out << "<line x1=\"" << x_of(1) << "\" y1=\"" << top - 6 << "\" x2=\"" << x_of(1) << "\" y2=\"" << height - 30
      << "\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>\n";
  double y = top;
  for (const auto& r : results) {
    const bool met = std::isfinite(r.ratio) && r.ratio <= r.t->bound;
    out << "<text x=\"" << left - 8 << "\" y=\"" << y + bar - 4 << "\" text-anchor=\"end\">" << r.t->family << " "
        << r.t->dualq << " ÷ " << r.t->baseline << " (" << r.type << ")</text>\n";
    if (std::isfinite(r.ratio)) {
      out << "<rect x=\"" << left << "\" y=\"" << y << "\" width=\"" << x_of(r.ratio) - left << "\" height=\"" << bar
          << "\" fill=\"" << (met ? "#3a7d44" : "#c0392b") << "\"/>\n";
      out << "<text x=\"" << x_of(r.ratio) + 4 << "\" y=\"" << y + bar - 4 << "\">" << format("%.2f", r.ratio) << "</text>\n";
    }
    out << "<line x1=\"" << x_of(r.t->bound) << "\" y1=\"" << y - 2 << "\" x2=\"" << x_of(r.t->bound) << "\" y2=\""
        << y + bar + 2 << "\" stroke=\"black\" stroke-width=\"2\"/>\n";
    y += bar + gap;
  }
  out << "</svg>\n";
  return out.str();
}

bool write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) {
    std::cerr << "bench_report: cannot write " << path << "\n";
    return false;
  }
  out << text;
  return bool(out);
}

}  // namespace

int main(int argc, char** argv) {
  options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= argc) {
        std::cerr << "bench_report: " << arg << " needs a value\n";
        std::exit(1);
      }
      into = argv[++i];
    };
    if (arg == "--md") value(opt.md);
    else if (arg == "--svg") value(opt.svg);
    else if (arg == "--machine") value(opt.machine);
    else if (arg == "--compiler") value(opt.compiler);
    else if (arg == "--flags") value(opt.flags);
    else if (arg == "--command") value(opt.command);
    else if (arg == "--repetitions") {
      std::string n;
      value(n);
      opt.repetitions = std::atoi(n.c_str());
    } else opt.inputs.push_back(arg);
  }
  if (opt.inputs.empty()) {
    std::cerr << "usage: bench_report [--md FILE] [--svg FILE] [--machine TEXT] [--compiler TEXT] [--flags TEXT] "
                 "[--command TEXT] [--repetitions N] [cases.list...] results.csv...\n";
    return 1;
  }
  results res;
  for (const auto& path : opt.inputs)
    if (!read_csv(path, res)) return 1;
  bool any_error = false;
  const std::string all = tables(res, any_error);
  const auto evaluated = evaluate(res);
  const std::string goals = target_table(evaluated);
  std::cout << "Targets:\n\n"
            << goals << "\nAll cases:\n\n"
            << all;

  if (!opt.svg.empty() && !write_file(opt.svg, svg_chart(evaluated))) return 1;
  if (!opt.md.empty()) {
    std::ostringstream md;
    md << "# Benchmarks: dualq against GLM\n\n"
       << "<!-- Generated by bench/report (bench/report.cpp); edit those, not this file. -->\n\n"
       << "Every dualq case runs beside its GLM twin in the same binary and the same run, and each case first "
          "checks that it computes the same motions, points or interpolations as its twin (a mismatch is an "
          "error row, never a number). Times are the **median over repetitions of CPU time per item** (one "
          "product, point, normalization, interpolation or blend); only the ratios mean anything across "
          "machines, since absolute times move with compiler and flags by up to 5×.\n\n"
       << "- Machine: " << (opt.machine.empty() ? "not recorded" : opt.machine) << "\n"
       << "- Compiler: " << (opt.compiler.empty() ? "not recorded" : opt.compiler) << "\n"
       << "- Flags: `" << (opt.flags.empty() ? "not recorded" : opt.flags) << "`\n"
       << "- GLM: Debian libglm-dev 0.9.9.8, default configuration (no GLM_FORCE_INTRINSICS)\n"
       << "- Google Benchmark 1.7.1; repetitions: " << (opt.repetitions > 0 ? std::to_string(opt.repetitions) : "?")
       << ", interleaved in random order across each binary's cases (a case and its baseline are measured over the same "
          "stretch of time)\n";
    if (!opt.command.empty()) md << "- Produced by: `" << opt.command << "`\n";
    md << "\n![dualq ÷ baseline ratios](images/benchmark-ratios.svg)\n\n"
       << "## Targets\n\n"
       << goals << "\n"
       << "## Where a target is missed, and why\n\n"
       << misses(evaluated) << "\n"
       << "## The families\n\n"
       << "- `compose_1024`: 1024 independent products `out[i] = a[i] * b[i]` of random rigid motions. "
          "`glm_mat4`, `glm_dualquat`: GLM's types; `dualq_scalar`: `dual_quaternion * dual_quaternion` on an "
          "array of structures; `dualq_batch`: `batch * batch` (include/dualq/batch.hpp, structure of arrays, "
          "16 floats or 8 doubles per batch).\n"
       << "- `chain_16`: one dependent chain `acc = q[15] * (… (q[0] * start))` per iteration: latency, since "
          "each product waits for the previous one.\n"
       << "- `apply_4096` (in cache) and `apply_1M` (streamed): one motion applied to many points. "
          "`glm_affine3x4`: `glm::mat4x3 * vec4(p, 1)`; `glm_mat4`; `glm_dualquat`: `dualquat * vec3`; "
          "`dualq_closed_form`: `rotate(q0, p) + t` per point (Goldman §1.4.1); `dualq_batch`: "
          "`transform_points(q, in, out, n)` (one conversion to a 3x4, then a vectorized loop); `dualq_soa`: "
          "`transform_points(batch, vec3_batch)` on points stored as structure of arrays (different layout "
          "from the GLM side, shown for reference); `copy_bound`: a plain copy loop over the same arrays.\n"
       << "- `normalize_1024`: renormalizing 1024 drifted dual quaternions; `glm_normalize` restores |q0| = 1 "
          "only, dualq restores |q0| = 1 and q0·q1 = 0 (Goldman §1.5.2).\n"
       << "- `sclerp_256`: 256 interpolations including the Goldman §1.6 edge cases (identical ends, b = −a, pure "
          "translations, a relative half turn, a relative turn of 1e-6 rad, t = 0, 1); every output is checked "
          "finite. `glm_matrix_route`: decompose the mat4 ends (quat_cast + translation column), slerp + lerp, "
          "recompose (mat4_cast); `dualq_sclerp`: sclerp(a, b, t); `dualq_batch`: sclerp(batch, batch, t[lanes]) "
          "(batch.hpp, 16 floats / 8 doubles per batch, the inputs stored as batches).\n"
       << "- `to_mat4_1024`, `from_mat4_1024`: 1024 conversions between unit dual quaternions and rigid 4x4 "
          "matrices. `glm_dualquat_cast` checks nothing; `dualq_from_mat4` checks rigidity (asserting form), "
          "`dualq_try_from_mat4` the same as std::optional; "
          "`dualq_from_rigid_mat4` is the unchecked path for matrices known to be rigid.\n"
       << "- `blend2_256`, `blend4_256`: DLB of 2 or 4 motions. `glm_dualquat`: Σ wᵢ qᵢ sign-aligned, then "
          "glm::normalize; `glm_mat4_lbs`: linear blend skinning Σ wᵢ Mᵢ (not rigid; the usual matrix route).\n"
       << "- `skin_10k` (in cache), `skin_1M` (streamed): skinning whole meshes, per vertex, float, 4 influences, "
          "positions + normals, 64 joints, random weights (docs/skinning.md). `dualq_dqs_simd`: `skin(dqs_job)`; "
          "`dualq_dqs_scalar`: its scalar kernel; `dualq_lbs_simd`: `skin(lbs_job)` (3x4 matrix palette); "
          "`glm_mat4_lbs`: Σ wᵢ Mᵢ on glm::mat4, then M · vec4; `glm_dualquat_dlb`: Σ wᵢ qᵢ (signs aligned to the "
          "dominant influence), glm::normalize, q · v.\n\n"
       << "## All cases\n\n"
       << all;
    if (!write_file(opt.md, md.str())) return 1;
  }
  if (any_error) std::cerr << "bench_report: some cases FAILED their correctness check (see the table)\n";
  return any_error ? 1 : 0;
}
