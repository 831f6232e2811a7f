// Fig 2 from a real `footbench run all` (the nominal model, experiments/*.toml), as scripts/run.sh
// does it. Slow: the run solves every load point of the three experiments (~5-15 s).
#include <gtest/gtest.h>

#include <cstdlib>
#include <sys/wait.h>

#include "plot/fig2.hpp"
#include "plot_fixture.hpp"

namespace footbench::plot {
namespace {
using namespace footbench::plot::testing;

int run_cli(const std::string& args, const fs::path& log) {
  const std::string cmd = std::string(FOOTBENCH_CLI) + " " + args + " > " + log.string() + " 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

TEST(SlowPlotFromRealRun, Fig2OfTheNominalModel) {
  TempDir tmp("real_run");
  const fs::path results = tmp.path() / "results", log = tmp.path() / "log.txt";
  ASSERT_EQ(run_cli("run all --out " + results.string(), log), 0) << read_file(log);
  ASSERT_EQ(run_cli("plot fig2 --from " + results.string() + " --out " +
                        (tmp.path() / "plots" / "fig2.png").string(),
                    log),
            0)
      << read_file(log);
  const OutputPaths out = output_paths((tmp.path() / "plots" / "fig2").string(), "");
  const PngImage img = decode_png(out.png());
  EXPECT_EQ(img.width, 2250u);
  EXPECT_EQ(img.height, 1680u);
  EXPECT_GT(grey_variance(img), 600.0);  // same threshold as the fixture figure (fig2_test.cpp)
  expect_valid_svg(out.svg(), 7.5 * 72, 5.6 * 72);
  expect_valid_pdf(out.pdf());

  // Every results file is one series, every experiment it names one more; one data block each
  // unless a case has no converged point at all.
  const Fig2Data d = load_fig2_data(results);
  std::size_t files = 0, blocks = 0, failed = 0, total = 0;
  for (const char* e : {"ker1987", "yawar2021", "welte2018"})
    for (const auto& f : fs::directory_iterator(results / e)) files += f.path().extension() == ".csv";
  for (const Panel* p : {&d.ker, &d.yawar, &d.welte}) {
    blocks += p->experiments.size();
    for (const auto& s : p->sims) {
      blocks += s.x.empty() ? 0 : 1;
      failed += s.failed;
      total += s.total;
    }
  }
  EXPECT_EQ(d.ker.sims.size() + d.yawar.sims.size() + d.welte.sims.size(), files);
  EXPECT_EQ(d.ker.sims.size(), 7u);  // the paper's seven Ker runs (Ker et al. 1987; D'Hondt et al. 2024 Fig 2A)
  const std::string gp = read_file(out.script());
  EXPECT_EQ(count_of(gp, "\ne\n"), blocks);
  const std::string caption = failed == 0 ? "Not drawn: none (all " + std::to_string(total)
                                          : "Not drawn (solve failed): " + std::to_string(failed) +
                                                " of " + std::to_string(total);
  EXPECT_NE(gp.find(caption), std::string::npos) << caption;
}

}  // namespace
}  // namespace footbench::plot
