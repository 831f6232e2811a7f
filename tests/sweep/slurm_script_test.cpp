// The SLURM side without a cluster (sweep/slurm.hpp): array specifications, the batch script and
// the options' named errors. The real cluster is tests/slurm/run_cluster_test.sh.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "io/input_error.hpp"
#include "sweep/slurm.hpp"

namespace footbench::sweep {
namespace {

using ::testing::HasSubstr;

TEST(SweepSlurm, ArraySpecCompressesRuns) {
  EXPECT_EQ(array_spec({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(array_spec({0, 1, 2, 3, 7, 9, 10}), "0-3,7,9-10");
  EXPECT_EQ(array_spec({5}), "5");
  EXPECT_EQ(array_spec({}), "");
}

TEST(SweepSlurm, BatchScriptRunsOneTaskPerArrayIndex) {
  SlurmOptions o;
  o.cpus_per_task = 2;
  o.max_running = 4;
  o.sbatch_args = {"--account=lab"};
  const std::string s = sbatch_script("/data/sw", "fascia", {0, 1, 2, 5}, "/opt/fb/footbench", o);
  EXPECT_THAT(s, HasSubstr("#!/bin/bash\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --job-name=footbench-fascia\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --array=0-2,5%4\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --output=/data/sw/slurm/%A_%a.out\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --cpus-per-task=2\n"));
  EXPECT_THAT(s, HasSubstr("#SBATCH --account=lab\n"));
  EXPECT_THAT(s, HasSubstr("\nexec '/opt/fb/footbench' sweep task '/data/sw' --index \"$SLURM_ARRAY_TASK_ID\" "
                           "--threads \"${SLURM_CPUS_PER_TASK:-1}\"\n"));
  EXPECT_THAT(s, ::testing::Not(HasSubstr("--time")));
}

TEST(SweepSlurm, OptionErrorsAreNamed) {
  auto error = [](SlurmOptions o) {
    try {
      check_slurm_options(o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SlurmOptions o;
  EXPECT_EQ(error(o), "no error");
  o.time = "1-02:00:00";
  EXPECT_EQ(error(o), "no error");
  o.time = "90";
  EXPECT_EQ(error(o), "command line: --time = 90: must be HH:MM:SS or D-HH:MM:SS");
  o.time.clear();
  o.partition = "a b";
  EXPECT_THAT(error(o), HasSubstr("--partition = a b: must be a partition name"));
  o.partition.clear();
  o.cpus_per_task = 0;
  EXPECT_EQ(error(o), "command line: --cpus-per-task = 0: must be from 1 to 1024");
  o.cpus_per_task = 1;
  o.sbatch_args = {"account=lab"};
  EXPECT_THAT(error(o), HasSubstr("--sbatch-arg = account=lab: must be one sbatch option"));
}

}  // namespace
}  // namespace footbench::sweep
