// Where the time of a gait solve goes (issue 25): a study case solved as `gait predict` solves it,
// with every iteration's wall time split into the problem's evaluations (objective, gradient,
// constraints, Jacobian: footbench's callbacks), MUMPS's analysis, numeric factorisations and
// back-solves, and the rest (IPOPT's own work: assembling the KKT matrix, residuals, line search,
// L-BFGS updates); with MUMPS's size and flop count of each factorisation and the flop rate it
// reached, against the dense rate (dgemm) of this machine's BLAS measured in the same process.
//
// Usage: build/footbench_bench_solver STUDY/CASE [--mesh N] [--max-iter N] [--tol X]
//            [--ordering NAME] [--hessian NAME] [--guess FILE|DIR] [--guess-missing default]
//            [--ipopt NAME=VALUE ...] [--threads N] [--dgemm N,N,...] [--from-iteration K]
//            [--mumps-icntl K=V ...] [--csv FILE] [--progress]
//   --from-iteration K  the "steady" columns count iterations K.. only (default 20: L-BFGS's
//                       memory is full and the KKT system has its final size)
//   --mumps-icntl K=V   MUMPS's ICNTL(K) = V before every call (an experiment: other iterates)
//   --csv FILE          one row per MUMPS call (iteration, phase, time, order, entries, flops, pivots),
//                       written as it ends
//   --progress          IPOPT's progress lines on stderr
//   --no-iterate-file   no .last_iterate kept during the solve (gait predict keeps one; see main)
//
// How MUMPS's numbers are obtained. IPOPT 3.11.9's MumpsSolverInterface keeps its MUMPS instance
// private and prints none of MUMPS's statistics (it has no mumps_print_level; it silences MUMPS's
// ICNTL(1..4)). IPOPT's TimingStatistics split the linear systems into factorisation and
// back-solve, but its factorisation timer also holds IPOPT's own preparation of the matrix. So
// this program defines dmumps_c itself: the dynamic linker binds IPOPT's call to this definition
// (exported from the executable, CMakeLists.txt), which times the call, reads INFOG/RINFOG from the
// very structure IPOPT factorises, and calls MUMPS's dmumps_c (dlsym RTLD_NEXT). Nothing is
// changed: the same arguments reach MUMPS, and the program links its libraries in footbench's
// order, so that MUMPS's BLAS is OpenBLAS as in `footbench gait predict` (not ATLAS's dgemm_,
// which Ceres also brings); the iterates are then gait predict's to the bit (checked: 15
// iterations of sagittal_4seg at 8 intervals, every progress line the same). src/ocp/
// ipopt_solver.cpp needs no option of its own for this. (Replaying a dumped KKT system with MUMPS
// would measure one matrix, not every factorisation of the solve.)
//
// MUMPS's quantities (MUMPS 5.5 user's guide, section "Information parameters"): RINFOG(1) the
// flops the analysis estimates for the elimination, RINFOG(3) the flops of the elimination as done
// (with delayed pivots), INFOG(3)/INFOG(9) the real space estimated/used for the factors,
// INFOG(20)/INFOG(29) the entries in the factors estimated/effective, INFOG(7) the ordering used
// (0 AMD, 2 AMF, 3 SCOTCH, 4 PORD, 5 METIS, 6 QAMD), INFOG(12) negative pivots, INFOG(13) delayed
// pivots, INFOG(19)/INFOG(22) the memory (MB) estimated/used, in millions.
#include <dlfcn.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <numeric>
#include <random>
#include <sstream>
#include <streambuf>
#include <optional>
#include <string>
#include <vector>

#include <dmumps_c.h>

#include "cli/cmd_gait_predict.hpp"
#include "io/input_error.hpp"
#include "predict/gait_prediction.hpp"
#include "predict/gait_study.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// ---------------------------------------------------------------------------------------------
// The MUMPS calls of the solve, as IPOPT makes them.

struct MumpsCall {
  int job = 0;        // 1 analysis, 2 factorisation, 3 back-solve (-1/-2: start/end of an instance)
  int iteration = 0;  // IPOPT's iteration it belongs to (the progress line that follows it)
  double seconds = 0;
  int n = 0;          // order of the KKT matrix
  long long nnz = 0;  // entries of its lower triangle given to MUMPS
  int nrhs = 0;       // back-solve: right-hand sides
  int status = 0;     // INFOG(1)
  int ordering = -1;  // INFOG(7)
  double flops_estimated = 0, flops = 0;          // RINFOG(1), RINFOG(3)
  long long factor_entries_estimated = 0, factor_entries = 0;  // INFOG(20), INFOG(29)
  long long factor_reals = 0;                     // INFOG(9) (negative: millions)
  int negative_pivots = 0, delayed_pivots = 0;    // INFOG(12), INFOG(13)
  int memory_MB = 0;                              // INFOG(22)
};

std::vector<MumpsCall> g_calls;
// Progress lines written so far (ProgressCounter): a header, then IPOPT's iterations 0, 1, ...
int g_progress_lines = 0;

// --csv: one row per MUMPS call, written as the call ends (a run stopped early keeps its rows).
std::FILE* g_csv = nullptr;

const char* ordering_name(int code);

void write_csv_row(const MumpsCall& m) {
  if (g_csv == nullptr) return;
  std::fprintf(g_csv, "%d,%s,%.6f,%d,%lld,%d,%s,%.6g,%.6g,%lld,%lld,%d,%d,%d,%.4f\n", m.iteration,
               m.job == 1 ? "analysis" : m.job == 2 ? "factorisation" : "back-solve", m.seconds, m.n, m.nnz, m.nrhs,
               ordering_name(m.ordering), m.flops, m.flops_estimated, m.factor_entries, m.factor_entries_estimated,
               m.delayed_pivots, m.negative_pivots, m.memory_MB,
               m.job == 2 && m.seconds > 0 ? m.flops / m.seconds / 1e9 : 0.0);
  std::fflush(g_csv);
}

// MUMPS encodes a count above 2^31 as minus the count in millions.
long long mumps_count(int value) { return value < 0 ? -1000000LL * value : value; }

using DmumpsC = void (*)(DMUMPS_STRUC_C*);

DmumpsC real_dmumps_c() {
  static DmumpsC real = [] {
    void* f = dlsym(RTLD_NEXT, "dmumps_c");
    if (f == nullptr) {
      std::fprintf(stderr, "bench_solver: MUMPS's dmumps_c not found after this program (%s)\n", dlerror());
      std::abort();
    }
    return reinterpret_cast<DmumpsC>(f);
  }();
  return real;
}

}  // namespace

// --mumps-icntl K=V: MUMPS controls IPOPT 3.11.9 has no option for (e.g. ICNTL(12), the ordering
// of symmetric indefinite matrices on the graph compressed by 2x2 pivots), set before every call.
// An experiment: the iterates then differ from gait predict's.
std::vector<std::pair<int, int>> g_icntl;

// IPOPT's every call into MUMPS lands here (see the comment at the top).
extern "C" void dmumps_c(DMUMPS_STRUC_C* id) {
  const int job = id->job;
  if (job == 1 || job == 2 || job == 3)
    for (const auto& [k, v] : g_icntl) id->icntl[k - 1] = v;
  const Clock::time_point t0 = Clock::now();
  real_dmumps_c()(id);
  const double seconds = seconds_between(t0, Clock::now());
  if (job != 1 && job != 2 && job != 3) return;
  MumpsCall c;
  c.job = job;
  // The line of iteration k is written once its step has been taken: the calls before it (after
  // the line of k - 1) belong to iteration k.
  c.iteration = std::max(0, g_progress_lines - 1);
  c.seconds = seconds;
  c.n = id->n;
  c.nnz = id->nnz > 0 ? static_cast<long long>(id->nnz) : id->nz;
  c.nrhs = job == 3 ? id->nrhs : 0;
  c.status = id->infog[0];
  c.ordering = id->infog[6];
  c.flops_estimated = id->rinfog[0];
  c.flops = id->rinfog[2];
  c.factor_entries_estimated = mumps_count(id->infog[19]);
  c.factor_entries = mumps_count(id->infog[28]);
  c.factor_reals = mumps_count(id->infog[8]);
  c.negative_pivots = id->infog[11];
  c.delayed_pivots = id->infog[12];
  c.memory_MB = id->infog[21];
  g_calls.push_back(c);
  write_csv_row(c);
}

namespace {

// Counts the solve's progress lines (a header, then one per IPOPT iteration) to tell which
// iteration each MUMPS call belongs to; forwards them to stderr if asked.
class ProgressCounter : public std::streambuf {
 public:
  explicit ProgressCounter(bool echo) : echo_(echo) {}
 protected:
  int overflow(int ch) override {
    if (ch == EOF) return 0;
    if (echo_) std::fputc(ch, stderr);
    if (ch == '\n') ++g_progress_lines;
    return ch;
  }
 private:
  bool echo_;
};

// ---------------------------------------------------------------------------------------------
// The dense rate: C = A B by the BLAS's dgemm (OpenBLAS, one thread as the solves run it).

using Dgemm = void (*)(const char*, const char*, const int*, const int*, const int*, const double*,
                       const double*, const int*, const double*, const int*, const double*, double*,
                       const int*);

double dgemm_gflops(int n, int repeat) {
  auto* f = reinterpret_cast<Dgemm>(dlsym(RTLD_DEFAULT, "dgemm_"));
  if (f == nullptr) return 0;
  std::vector<double> a(static_cast<std::size_t>(n) * n), b(a.size()), c(a.size(), 0.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double& v : a) v = u(rng);
  for (double& v : b) v = u(rng);
  const double one = 1, zero = 0;
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    const Clock::time_point t0 = Clock::now();
    f("N", "N", &n, &n, &n, &one, a.data(), &n, b.data(), &n, &zero, c.data(), &n);
    best = std::min(best, seconds_between(t0, Clock::now()));
  }
  return 2.0 * n * n * static_cast<double>(n) / best / 1e9;
}

int blas_threads_now() {
  void* get = dlsym(RTLD_DEFAULT, "openblas_get_num_threads");
  return get == nullptr ? 0 : reinterpret_cast<int (*)()>(get)();
}

std::string load_average() {
  std::ifstream f("/proc/loadavg");
  std::string one, five, fifteen;
  f >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size() / 2;
  return v.size() % 2 ? v[k] : 0.5 * (v[k - 1] + v[k]);
}

const char* ordering_name(int code) {
  switch (code) {
    case 0: return "AMD";
    case 1: return "given";
    case 2: return "AMF";
    case 3: return "SCOTCH";
    case 4: return "PORD";
    case 5: return "METIS";
    case 6: return "QAMD";
    default: return "?";
  }
}

int usage(const std::string& why) {
  std::fprintf(stderr,
               "bench_solver: %s\nusage: footbench_bench_solver STUDY/CASE [--mesh N] [--max-iter N] [--tol X]\n"
               "  [--ordering NAME] [--hessian NAME] [--guess FILE|DIR] [--guess-missing default]\n"
               "  [--ipopt NAME=VALUE ...] [--threads N] [--dgemm N,N,...] [--from-iteration K]\n"
               "  [--mumps-icntl K=V ...] [--csv FILE] [--progress]\n",
               why.c_str());
  return 2;
}

bool parse_int(const std::string& s, int& out) {
  char* end = nullptr;
  const long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < 0 || v > 100000000) return false;
  out = static_cast<int>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace footbench;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a log being followed sees every line
  std::string case_path, csv_file;
  std::vector<int> dgemm_sizes{1000, 1500, 2000};
  int from_iteration = 20;
  bool echo_progress = false, keep_iterate = true;
  GaitRun o;
  o.out_root = "results";
  std::optional<int> mesh, max_iterations;
  std::optional<double> tolerance;
  std::optional<std::string> ordering, hessian;
  std::string guess;
  bool hold_missing = false;
  std::vector<std::string> ipopt_texts;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](std::string& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    int n = 0;
    if (a == "--progress") {
      echo_progress = true;
    } else if (a == "--no-iterate-file") {
      keep_iterate = false;
    } else if (a == "--mesh" || a == "--max-iter" || a == "--threads" || a == "--from-iteration") {
      if (!value(v) || !parse_int(v, n)) return usage(a + " needs a non-negative integer");
      if (a == "--mesh") mesh = n;
      if (a == "--max-iter") max_iterations = n;
      if (a == "--threads") o.threads = n;
      if (a == "--from-iteration") from_iteration = n;
    } else if (a == "--tol") {
      if (!value(v)) return usage("--tol needs a number");
      char* end = nullptr;
      const double t = std::strtod(v.c_str(), &end);
      if (*end != '\0' || !(t > 0)) return usage("--tol needs a positive number, not \"" + v + "\"");
      tolerance = t;
    } else if (a == "--ordering") {
      if (!value(v)) return usage("--ordering needs a name");
      const auto& names = ocp::mumps_orderings();
      if (std::find(names.begin(), names.end(), v) == names.end()) return usage("unknown --ordering \"" + v + "\"");
      ordering = v;
    } else if (a == "--hessian") {
      if (!value(v)) return usage("--hessian needs a name");
      hessian = v;
    } else if (a == "--guess") {
      if (!value(v)) return usage("--guess needs a file or folder");
      guess = v;
    } else if (a == "--guess-missing") {
      if (!value(v) || (v != "default" && v != "error")) return usage("--guess-missing takes default or error");
      hold_missing = v == "default";
    } else if (a == "--ipopt") {
      if (!value(v)) return usage("--ipopt needs NAME=VALUE");
      ipopt_texts.push_back(v);
    } else if (a == "--mumps-icntl") {
      const std::size_t eq = i + 1 < argc ? std::string(argv[i + 1]).find('=') : std::string::npos;
      int k = 0, val = 0;
      if (!value(v) || eq == std::string::npos || !parse_int(v.substr(0, eq), k) || k < 1 || k > 60)
        return usage("--mumps-icntl needs K=V with K in 1..60, not \"" + v + "\"");
      char* end = nullptr;
      const long lv = std::strtol(v.c_str() + eq + 1, &end, 10);
      if (*end != '\0' || end == v.c_str() + eq + 1) return usage("--mumps-icntl: V must be an integer in \"" + v + "\"");
      val = static_cast<int>(lv);
      g_icntl.emplace_back(k, val);
    } else if (a == "--csv") {
      if (!value(csv_file)) return usage("--csv needs a file");
    } else if (a == "--dgemm") {
      if (!value(v)) return usage("--dgemm needs sizes, e.g. 1000,2000");
      dgemm_sizes.clear();
      std::stringstream ss(v);
      for (std::string item; std::getline(ss, item, ',');) {
        if (!parse_int(item, n) || n < 100 || n > 8000) return usage("--dgemm sizes must be 100..8000, not \"" + item + "\"");
        dgemm_sizes.push_back(n);
      }
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else if (case_path.empty()) {
      case_path = a;
    } else {
      return usage("one case only (\"" + case_path + "\", then \"" + a + "\")");
    }
  }
  if (case_path.empty()) return usage("no STUDY/CASE");

  try {
    // The case as gait predict overlays these options on it (cli/cmd_gait_predict.cpp).
    GaitCase c = find_gait_case(case_path);
    if (mesh) c.ocp.mesh_intervals = *mesh;
    if (max_iterations) c.max_iterations = *max_iterations;
    if (tolerance) c.tolerance = *tolerance;
    if (ordering) c.ordering = *ordering;
    if (hessian) c.hessian = *hessian;
    if (!guess.empty()) {
      c.guess.kind = GuessKind::kFile;
      c.guess.file = guess;
    }
    c.guess.hold_missing = hold_missing;
    cli::add_command_line_ipopt_options(c, ipopt_texts);

    // The dense rate first, with OpenBLAS on one thread as the solve will have it (unless
    // OPENBLAS_NUM_THREADS says otherwise: the solve then keeps the user's count too).
    if (std::getenv("OPENBLAS_NUM_THREADS") == nullptr)
      if (void* set = dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) reinterpret_cast<void (*)(int)>(set)(1);
    std::printf("case %s; load average before: %s (2 cores)\n", c.label().c_str(), load_average().c_str());
    for (const auto& [k, v] : g_icntl)
      std::printf("MUMPS ICNTL(%d) = %d before every call (not gait predict's iterates)\n", k, v);
    double peak = 0;
    for (int n : dgemm_sizes) {
      const double r = dgemm_gflops(n, 3);
      peak = std::max(peak, r);
      std::printf("dgemm n=%d (best of 3, %d BLAS thread%s): %.2f GFLOP/s\n", n, blas_threads_now(),
                  blas_threads_now() == 1 ? "" : "s", r);
    }

    if (!csv_file.empty()) {
      g_csv = std::fopen(csv_file.c_str(), "w");
      if (g_csv == nullptr) throw InputError("command line", "--csv", csv_file, "cannot be written");
      std::fputs("iteration,job,seconds,kkt_order,kkt_entries,nrhs,ordering,flops,flops_estimated,factor_entries,"
                 "factor_entries_estimated,delayed_pivots,negative_pivots,memory_MB,GFLOP_per_s\n",
                 g_csv);
    }
    // As `gait predict` runs it: the last iterate kept every 10 iterations, which has IPOPT hand
    // over its multipliers at every iteration (IpoptOptions::capture_state). Measured: without
    // it the iterates differ from gait predict's in the 8th digit from iteration 3 on
    // (sagittal_4seg, 8 intervals), so it is kept, in a file of its own that is removed after.
    const std::string iterate_file = "/tmp/footbench_bench_solver." + std::to_string(getpid()) + ".last_iterate";
    if (keep_iterate) o.iterate_file = iterate_file;
    ProgressCounter counter(echo_progress);
    std::ostream progress(&counter);
    o.progress = &progress;
    const Clock::time_point t0 = Clock::now();
    const GaitPrediction p = predict_gait(c, o);
    const double whole_s = seconds_between(t0, Clock::now());
    if (keep_iterate) std::remove(iterate_file.c_str());
    const ocp::SolveResult& s = p.solve;

    // Totals of MUMPS's phases, overall and from `from_iteration` on.
    struct Phase {
      int calls = 0;
      double seconds = 0;
    };
    Phase analysis, factor, solve, factor_steady, solve_steady;
    int rhs = 0;
    std::vector<double> factor_times, rates, flops, entries;
    for (const MumpsCall& m : g_calls) {
      Phase& all = m.job == 1 ? analysis : m.job == 2 ? factor : solve;
      all.calls++;
      all.seconds += m.seconds;
      if (m.job == 3) rhs += m.nrhs;
      if (m.iteration >= from_iteration && m.job != 1) {
        Phase& st = m.job == 2 ? factor_steady : solve_steady;
        st.calls++;
        st.seconds += m.seconds;
      }
      if (m.job == 2 && m.iteration >= from_iteration) {
        factor_times.push_back(m.seconds);
        flops.push_back(m.flops);
        entries.push_back(static_cast<double>(m.factor_entries));
        if (m.seconds > 0) rates.push_back(m.flops / m.seconds / 1e9);
      }
    }
    const int its = std::max(1, s.iterations);
    const double mumps_s = analysis.seconds + factor.seconds + solve.seconds;
    const double rest_s = std::max(0.0, s.solve_time_s - s.evaluation_time_s - s.callback_time_s - mumps_s);
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);

    std::printf("\nNLP: %d variables, %d constraints (%d equalities, %d inequalities), mesh %d; ordering %s, "
                "limited_memory_aug_solver %s\n",
                p.ocp->num_variables(), p.ocp->num_constraints(), p.ocp->num_equalities(), p.ocp->num_inequalities(),
                p.ocp->mesh_intervals(), s.ordering.c_str(), s.limited_memory_aug_solver.c_str());
    std::printf("IPOPT: %s; %d iterations, objective %.6g, constraint violation %.2e\n", s.status.c_str(),
                s.iterations, s.objective, s.constraint_violation);
    std::printf("whole run %.1f s (setup %.1f, solve %.1f, decoding %.1f); peak resident memory %.0f MB\n", whole_s,
                p.setup_time_s, s.solve_time_s, p.postprocess_time_s, static_cast<double>(ru.ru_maxrss) / 1024.0);
    std::printf("\nper iteration (%d iterations)        total s    s/iteration   share\n", s.iterations);
    const auto row = [&](const char* what, double sec) {
      std::printf("  %-34s %9.2f   %9.4f   %5.1f %%\n", what, sec, sec / its, 100.0 * sec / std::max(1e-12, s.solve_time_s));
    };
    row("evaluations (f, grad f, g, Jacobian)", s.evaluation_time_s);
    row("MUMPS analysis", analysis.seconds);
    row("MUMPS numeric factorisation", factor.seconds);
    row("MUMPS back-solves", solve.seconds);
    row("rest (IPOPT's own work)", rest_s);
    row("footbench's hooks and progress", s.callback_time_s);
    row("solve", s.solve_time_s);
    std::printf("  MUMPS calls: %d analyses, %d factorisations (%.2f per iteration), %d back-solves with %d "
                "right-hand sides (%.2f per iteration)\n",
                analysis.calls, factor.calls, factor.calls / static_cast<double>(its), solve.calls, rhs,
                rhs / static_cast<double>(its));
    std::printf("  evaluation calls: objective %d, gradient %d, constraints %d, Jacobian %d\n", s.evaluations.objective.calls,
                s.evaluations.gradient.calls, s.evaluations.constraints.calls, s.evaluations.jacobian.calls);
    const int steady_its = std::max(0, s.iterations - from_iteration + 1);
    if (steady_its > 0)
      std::printf("  from iteration %d on (%d iterations): factorisation %.4f s/iteration, back-solves %.4f s/iteration\n",
                  from_iteration, steady_its, factor_steady.seconds / steady_its, solve_steady.seconds / steady_its);

    // The dense rate again after the solve: on a shared machine the two can differ; the higher
    // one is the nearer to the hardware's, and the factorisations are compared with it.
    double peak_after = 0;
    for (int n : dgemm_sizes) peak_after = std::max(peak_after, dgemm_gflops(n, 3));
    std::printf("\ndgemm after the solve: %.2f GFLOP/s (before: %.2f)\n", peak_after, peak);
    peak = std::max(peak, peak_after);

    // The factorisations: the first, and the distribution from `from_iteration` on.
    const MumpsCall* first = nullptr;
    const MumpsCall* last = nullptr;
    for (const MumpsCall& m : g_calls)
      if (m.job == 2) {
        if (first == nullptr) first = &m;
        last = &m;
      }
    if (last != nullptr) {
      std::printf("\nMUMPS factorisation (ordering used: %s, INFOG(7) = %d)\n", ordering_name(last->ordering), last->ordering);
      const auto show = [&](const char* label, const MumpsCall& m) {
        std::printf("  %-6s KKT order %d, %lld entries; factors %lld entries (estimated %lld), %lld reals; "
                    "%.3g flops (estimated %.3g); %d delayed, %d negative pivots; %d MB; %.4f s, %.2f GFLOP/s\n",
                    label, m.n, m.nnz, m.factor_entries, m.factor_entries_estimated, m.factor_reals, m.flops,
                    m.flops_estimated, m.delayed_pivots, m.negative_pivots, m.memory_MB, m.seconds,
                    m.seconds > 0 ? m.flops / m.seconds / 1e9 : 0.0);
      };
      show("first", *first);
      show("last", *last);
      if (!factor_times.empty()) {
        const double r = median(rates);
        std::printf("  from iteration %d on, %zu factorisations: median %.4f s (min %.4f, max %.4f), %.3g flops, "
                    "%.3g factor entries; %.2f GFLOP/s median (min %.2f, max %.2f)\n",
                    from_iteration, factor_times.size(), median(factor_times),
                    *std::min_element(factor_times.begin(), factor_times.end()),
                    *std::max_element(factor_times.begin(), factor_times.end()), median(flops), median(entries), r,
                    rates.empty() ? 0.0 : *std::min_element(rates.begin(), rates.end()),
                    rates.empty() ? 0.0 : *std::max_element(rates.begin(), rates.end()));
        if (peak > 0)
          std::printf("  = %.1f %% of dgemm's %.2f GFLOP/s (median); at dgemm's rate a factorisation would take %.4f s\n",
                      100.0 * r / peak, peak, median(flops) / peak / 1e9);
      }
    }
    std::printf("load average after: %s (2 cores, shared with other jobs unless stated)\n", load_average().c_str());

    if (g_csv != nullptr) std::fclose(g_csv);
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_solver: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_solver: %s\n", e.what());
    return 1;
  }
}
