// Ceres reports a rejected evaluation (a NaN residual, as a failing load point has) through glog as
// a warning with a dump of the parameter block ("-nan" and all) on stderr; the point's status
// already says why it failed, so footbench logs only glog's fatal messages (equilibrium/static_solver.cpp
// sets glog's minloglevel when the program starts). Checked on stderr itself (file descriptor 2
// redirected to a file around a solve of a problem whose residual is NaN): silent as footbench
// runs, and the same solve with glog's default level prints the dump (so the check can fail).
#include <gtest/gtest.h>
#include <unistd.h>

#include <ceres/ceres.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "../temp_path.hpp"

namespace footbench {
namespace {

struct NanResidual {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] * std::numeric_limits<double>::quiet_NaN();
    return true;
  }
};

// What a Ceres solve of the NaN problem writes to file descriptor 2.
std::string stderr_of_nan_solve() {
  const std::string file = test::process_temp_path("footbench_ceres_quiet", ".txt").string();
  std::fflush(stderr);
  const int saved = dup(2);
  FILE* f = std::fopen(file.c_str(), "w");
  dup2(fileno(f), 2);
  {
    double x = 1.0;
    ceres::Problem problem;
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<NanResidual, 1, 1>(new NanResidual), nullptr, &x);
    ceres::Solver::Options opt;
    opt.logging_type = ceres::SILENT;
    opt.minimizer_progress_to_stdout = false;
    opt.max_num_iterations = 3;
    ceres::Solver::Summary summary;
    ceres::Solve(opt, &problem, &summary);
  }
  std::fflush(stderr);
  dup2(saved, 2);
  close(saved);
  std::fclose(f);
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(CeresLogging, ARejectedEvaluationPrintsNothingOnStderr) {
  EXPECT_GE(FLAGS_minloglevel, google::GLOG_FATAL);
  EXPECT_EQ(stderr_of_nan_solve(), "");
  // With glog's default level the same solve prints its dump: the check above can fail.
  const int level = FLAGS_minloglevel;
  FLAGS_minloglevel = google::GLOG_INFO;
  const std::string loud = stderr_of_nan_solve();
  FLAGS_minloglevel = level;
  EXPECT_NE(loud.find("nan"), std::string::npos) << loud;
}

}  // namespace
}  // namespace footbench
