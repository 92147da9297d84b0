// Issue 17 item 2: `ehagp plot` on real run and compare folders writes a
// non-empty PNG of the size its help documents (WIDTH x (0.7 + 1.6 rows) in at
// 150 dpi; tools/plot_runs.py), refuses what it cannot draw with exit 2, and
// `compare --controllers` runs exactly the controllers named. Each test runs
// the built CLI (without a shell) in a fresh temporary folder.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "cli_folder_test.hpp"

namespace ehagp::test {
namespace {

// Width and height of a PNG from its IHDR chunk (bytes 16..23, big-endian); {0, 0} when it is not a PNG.
std::pair<std::uint32_t, std::uint32_t> png_size(const std::string& bytes) {
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0 || bytes.compare(12, 4, "IHDR") != 0) return {0, 0};
  const auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

// Pixels of a figure of inches at 150 dpi (matplotlib truncates).
std::uint32_t pixels(double inches) { return static_cast<std::uint32_t>(inches * 150.0 + 1e-9); }

using PlotCommand = CliFolderTest;

TEST_F(PlotCommand, ARunFolderGivesThePapersFourPanelsAtTheDocumentedSize) {
  if (!python_with_matplotlib()) GTEST_SKIP() << "no /usr/bin/python3 with matplotlib";
  ASSERT_EQ(cli({"run", "--set", "simulation.duration_s=2", "--out", "r"}).code, 0);
  const CliResult r = cli({"plot", "r", "--out", "fig.png"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string png = slurp(work_ / "fig.png");
  EXPECT_GT(png.size(), 10000U);
  const auto [w, h] = png_size(png);
  EXPECT_EQ(w, pixels(7.0));
  EXPECT_EQ(h, pixels(0.7 + 1.6 * 4));  // x, u, e, d_hat
  EXPECT_FALSE(fs::exists(work_ / "fig.png.partial"));
}

TEST_F(PlotCommand, AMixOfCompareAndRunFoldersStacked) {
  if (!python_with_matplotlib()) GTEST_SKIP() << "no /usr/bin/python3 with matplotlib";
  ASSERT_EQ(cli({"compare", "--set", "simulation.duration_s=1", "--controllers", "smc,smc-gp", "--no-figures", "--out",
                 "c"}).code, 0);
  ASSERT_EQ(cli({"run", "--set", "simulation.duration_s=1", "--set", "gp.window=30", "--out", "w30"}).code, 0);
  const CliResult r =
      cli({"plot", "c", "w30", "--labels", "SMC,window 10,window 30", "--columns", "e,u", "--stacked", "--out", "s.png"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto [w, h] = png_size(slurp(work_ / "s.png"));
  EXPECT_EQ(w, pixels(3.2 * 3));  // three runs side by side
  EXPECT_EQ(h, pixels(0.7 + 1.6 * 2));
  const CliResult pdf = cli({"plot", "c", "w30", "--out", "o.pdf"});
  ASSERT_EQ(pdf.code, 0) << pdf.err;
  EXPECT_EQ(slurp(work_ / "o.pdf").substr(0, 5), "%PDF-");
}

TEST_F(PlotCommand, WhatCannotBeDrawnExitsTwo) {
  if (!python_with_matplotlib()) GTEST_SKIP() << "no /usr/bin/python3 with matplotlib";
  ASSERT_EQ(cli({"run", "--set", "simulation.duration_s=0.5", "--out", "r"}).code, 0);
  fs::create_directory(work_ / "empty");
  CliResult r = cli({"plot", "empty"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no log.csv"), std::string::npos) << r.err;
  r = cli({"plot", "r", "--columns", "x,nonsense"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no column nonsense"), std::string::npos) << r.err;
  r = cli({"plot", "r", "--labels", "a,b"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("2 labels for 1 runs"), std::string::npos) << r.err;
  r = cli({"plot", "r", "--out", "fig.svg"});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(".png or .pdf"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "plot.png"));
}

TEST_F(PlotCommand, CompareControllersRunsExactlyThose) {
  ASSERT_EQ(cli({"compare", "--set", "simulation.duration_s=0.5", "--no-figures", "--controllers",
                 "smc,smc-gp,smc-oracle,p-ff", "--out", "c"}).code, 0);
  ASSERT_TRUE(fs::exists(work_ / "c" / "smc-oracle" / "log.csv"));
  ASSERT_TRUE(fs::exists(work_ / "c" / "p-ff" / "log.csv"));
  const CliResult r =
      cli({"compare", "--set", "simulation.duration_s=0.5", "--controllers", "smc,smc-gp", "--no-figures", "--out", "c"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(work_ / "c" / "smc" / "log.csv"));
  EXPECT_TRUE(fs::exists(work_ / "c" / "smc-gp" / "log.csv"));
  EXPECT_FALSE(fs::exists(work_ / "c" / "smc-oracle" / "log.csv"));  // the earlier compare's is removed, not kept
  EXPECT_FALSE(fs::exists(work_ / "c" / "p-ff" / "log.csv"));
  EXPECT_NE(r.out.find("| smc-gp |"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("smc-oracle"), std::string::npos) << r.out;
  const CliResult bad = cli({"compare", "--controllers", "smc,smc-orcale", "--out", "d"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("(did you mean \"smc-oracle\"?)"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(work_ / "d"));
  EXPECT_EQ(cli({"compare", "--controllers", "smc,smc", "--out", "d"}).code, 2);
}

// Issue 25 item 1: the figures are PNG only unless --pdf, and two draws of the same runs give the same bytes
// (fixed layout, no timestamps), for the PNGs and the PDFs alike.
TEST_F(PlotCommand, FiguresArePngUnlessPdfAndTheSameBytesEachTime) {
  if (!python_with_matplotlib()) GTEST_SKIP() << "no /usr/bin/python3 with matplotlib";
  for (const char* out : {"a", "b"}) {
    const CliResult r = cli({"compare", "--set", "simulation.duration_s=3", "--out", out, "--pdf"});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const CliResult png = cli({"compare", "--set", "simulation.duration_s=3", "--out", "c"});
  ASSERT_EQ(png.code, 0) << png.err;
  for (const char* stem : {"fig2a_tracking", "fig2b_control", "fig3a_error", "fig3b_disturbance"}) {
    for (const char* ext : {".png", ".pdf"}) {
      const std::string name = std::string(stem) + ext;
      const std::string a = slurp(work_ / "a" / name);
      ASSERT_GT(a.size(), 1000U) << name;
      EXPECT_TRUE(a == slurp(work_ / "b" / name)) << name << " differs between two draws of the same runs";
    }
    EXPECT_TRUE(slurp(work_ / "c" / (std::string(stem) + ".png")) == slurp(work_ / "a" / (std::string(stem) + ".png")))
        << stem;
    EXPECT_FALSE(fs::exists(work_ / "c" / (std::string(stem) + ".pdf"))) << stem << ".pdf written without --pdf";
  }
  EXPECT_EQ(slurp(work_ / "a" / "fig2a_tracking.pdf").substr(0, 5), "%PDF-");
  EXPECT_EQ(cli({"compare", "--no-figures", "--pdf", "--out", "d"}).code, 2);
}

// Issue 25: a diverged run's statistics are not results: reproduce's table (terminal and report.md) shows them
// as "—" beside "diverged at t = ..." (README's table: the literal SMC+GP diverges at 3.66 s), and the runs whose
// square root of eq. (2) was clamped are named on the terminal as in the report.
TEST_F(PlotCommand, ReproduceShowsADivergedRunAsDashesAndWarnsOfClampsOnTheTerminal) {
  const CliResult r = cli({"reproduce", "--no-figures", "--out", "r"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string dashes = " — | — | — | — | — | — | — | — | diverged at t = 3.66 s |";  // 8 metric columns
  EXPECT_NE(r.out.find("| cobem2019 | smc-gp |" + dashes), std::string::npos) << r.out;
  const std::string report = slurp(work_ / "r" / "report.md");
  EXPECT_NE(report.find("| cobem2019 | smc-gp |" + dashes), std::string::npos) << report;
  EXPECT_EQ(r.out.find("| cobem2019-tuned | smc-gp | —"), std::string::npos) << r.out;  // completed: numbers
  EXPECT_NE(r.err.find("reproduce: warning: cobem2019 / smc-gp: "), std::string::npos) << r.err;
  EXPECT_NE(report.find("- **Warning**: cobem2019 / smc-gp: "), std::string::npos) << report;
  EXPECT_EQ(r.err.find("cobem2019-tuned / smc-gp"), std::string::npos) << r.err;
  EXPECT_NE(r.err.rfind("reproduce: wrote r/report.md"), std::string::npos) << r.err;
}


// Issue 25, round four: compare starts plot_figures.py before its runs, so that matplotlib loads while they compute,
// and writes a byte on the pipe of the script's --wait-fd once every run's files are written. The stand-in script
// waits for that byte (or the pipe's end) and then runs `then` with it in `got`, its arguments in `a`.
class EarlyFigureScript : public CliFolderTest {
 protected:
  // ehagp args with the stand-in as tools/plot_figures.py: `first` runs at its start, before it waits.
  CliResult with_script(std::vector<std::string> args, const std::string& then, const std::string& first = "") {
    const fs::path tools = root_ / "tools";
    fs::create_directory(tools);
    write_text(tools / "plot_figures.py",
               "import os, signal, sys, time\n"
               "a = sys.argv[1:]\n" + first +
               "got = os.read(int(a[a.index('--wait-fd') + 1]), 1)\n" + then);
    return run_cli({std::move(args), work_, {{"EHAGP_TOOLS_DIR", tools.string()}}, RLIM_INFINITY, 0});
  }
  CliResult compare_with_script(const std::string& then) {
    return with_script({"compare", "--set", "simulation.duration_s=2", "--controllers", "smc,smc-gp", "--out", "c"},
                       then);
  }
};

TEST_F(EarlyFigureScript, IsToldOnceEveryRunIsWritten) {
  const CliResult r = compare_with_script(
      "done = all(os.path.exists(os.path.join(a[0], k, 'metrics.json')) for k in ('smc', 'smc-gp'))\n"
      "open(os.path.join(a[0], 'script.txt'), 'w').write(f'{got!r} {done}')\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(work_ / "c" / "script.txt"), "b'1' True");
  EXPECT_NE(r.err.find("figures: written to c"), std::string::npos) << r.err;
}

// Issue 25, round six: with the byte, the script's --columns-fd file holds every run's log values (all columns but
// flags), exactly those of its log.csv read back (an empty cell as NaN), each run under its DIR argument's place and
// its name. The stand-in reads the file by its documented layout (apps/ehagp/figure_columns.hpp) and each log.csv
// with Python's csv module, and compares them value for value, the sign of a zero too.
const char* const kColumnFileCheck =
    "import array, csv, math\n"
    "fd = int(a[a.index('--columns-fd') + 1])\n"
    "data = os.pread(fd, os.fstat(fd).st_size, 0)\n"
    "head, _, body = data.partition(b'\\n\\n')\n"
    "lines = head.decode().split('\\n')\n"
    "names, at, seen = lines[1].split(','), 0, [lines[0]]\n"
    "for line in lines[2:]:\n"
    "    place, rows, name = line.split(' ', 2)\n"
    "    values = array.array('d', body[at:at + 8 * int(rows) * len(names)])\n"
    "    at += 8 * int(rows) * len(names)\n"
    "    with open(os.path.join(a[int(place)], name, 'log.csv'), newline='') as f:\n"
    "        table = list(csv.reader(f))\n"
    "    cells = [c for row in table[1:] for c in row[:len(names)]]\n"
    "    same = table[0] == names + ['flags'] and len(cells) == len(values) and all(\n"
    "        math.isnan(v) if c == '' else float(c) == v and math.copysign(1, float(c)) == math.copysign(1, v)\n"
    "        for c, v in zip(cells, values))\n"
    "    seen.append(f'{place} {name} {int(rows) == len(table) - 1 and same}')\n"
    "open('script.txt', 'w').write(' / '.join(seen) + f' / whole file {at == len(body)}')\n";

TEST_F(EarlyFigureScript, ItsColumnFileHoldsEveryRunsLogValues) {
  const CliResult r = compare_with_script(kColumnFileCheck);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(work_ / "script.txt"), "ehagp figure columns 1 / 0 smc True / 0 smc-gp True / whole file True");
}

// A run of more than 2^21 values (figure_columns.hpp, kMaxKeptValues: 104 857 rows of 20) is not kept: its log.csv
// is read instead, and ehagp's memory stays bounded. 104 s at 1 kHz is 104 001 rows, 105 s 105 001. The stand-in
// reports the file's run lines and whether its size is theirs (the values: the test above).
TEST_F(EarlyFigureScript, ARunTooLongForTheColumnFileIsLeftToItsCsv) {
  const std::string head =
      "fd = int(a[a.index('--columns-fd') + 1])\n"
      "data = os.pread(fd, os.fstat(fd).st_size, 0)\n"
      "head, _, body = data.partition(b'\\n\\n')\n"
      "lines = head.decode().split('\\n')\n"
      "size = sum(8 * int(l.split(' ')[1]) * len(lines[1].split(',')) for l in lines[2:])\n"
      "open('script.txt', 'w').write(' / '.join(lines[2:] + [str(size == len(body))]))\n";
  for (const char* seconds : {"104", "105"}) {
    const CliResult r = with_script({"compare", "--scenario", "cobem2019-1khz-noisy", "--set",
                                     std::string("simulation.duration_s=") + seconds, "--controllers", "smc,p-ff",
                                     "--out", "c"},
                                    head);
    ASSERT_EQ(r.code, 0) << r.err;
    const bool kept = std::string(seconds) == "104";
    EXPECT_EQ(slurp(work_ / "script.txt"), kept ? "0 104001 smc / 0 104001 p-ff / True" : "True") << seconds;
  }
}

TEST_F(EarlyFigureScript, ReproducesColumnFileHoldsBothScenariosRuns) {
  const CliResult r = with_script({"reproduce", "--out", "r"}, kColumnFileCheck);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(work_ / "script.txt"),
            "ehagp figure columns 1 / 0 smc True / 0 smc-gp True / 0 smc-oracle True / 1 smc True / 1 smc-gp True / "
            "1 smc-oracle True / whole file True");
}

// A run that fails after the script started: compare reports the run's error as without figures, and the script
// reads the pipe's end (nothing to draw) and has ended by the time ehagp exits; ehagp says nothing of figures.
TEST_F(EarlyFigureScript, AFailedRunEndsItWithoutAWordOfFigures) {
  fs::create_directory(work_ / "c");
  write_text(work_ / "c" / "smc-gp", "a file where the run's folder goes");
  const CliResult r = compare_with_script("time.sleep(0.5)\nopen('script.txt', 'w').write(repr(got))\n");
  const CliResult plain = cli({"compare", "--set", "simulation.duration_s=2", "--controllers", "smc,smc-gp", "--out",
                               "c", "--no-figures"});
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(r.code, plain.code);
  EXPECT_EQ(r.err, plain.err);  // the run's error alone, the same words
  EXPECT_EQ(r.err.find("figures"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(work_ / "script.txt"), "b''");  // written before ehagp exited: it waited for the script
}

// Issue 25, round five: reproduce starts the script once, for both scenarios' folders, before their six runs, and
// tells it when all six are written.
TEST_F(EarlyFigureScript, ReproduceTellsItOnceEveryRunOfBothScenariosIsWritten) {
  const CliResult r = with_script(
      {"reproduce", "--out", "r"},
      "done = all(os.path.exists(os.path.join(d, k, 'metrics.json')) for d in a[:2] for k in ('smc', 'smc-gp', "
      "'smc-oracle'))\n"
      "open('script.txt', 'w').write(f'{got!r} {done} {a[:2]}')\n");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(slurp(work_ / "script.txt"), "b'1' True ['r/cobem2019', 'r/cobem2019-tuned']");
  EXPECT_NE(r.err.find("figures: written to r/cobem2019\nfigures: written to r/cobem2019-tuned\n"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(work_ / "r" / "report.md"));
}

// A run of the second scenario fails after the script started: reproduce's message and status are those without
// figures, the script reads the pipe's end and has ended by the time ehagp exits.
TEST_F(EarlyFigureScript, AFailedReproduceRunEndsItWithoutAWordOfFigures) {
  fs::create_directories(work_ / "r" / "cobem2019-tuned");
  write_text(work_ / "r" / "cobem2019-tuned" / "smc-gp", "a file where the run's folder goes");
  const CliResult r = with_script({"reproduce", "--out", "r"}, "time.sleep(0.5)\nopen('script.txt', 'w').write(repr(got))\n");
  const CliResult plain = cli({"reproduce", "--out", "r", "--no-figures"});
  EXPECT_NE(r.code, 0);
  EXPECT_EQ(r.code, plain.code);
  EXPECT_EQ(r.err, plain.err);
  EXPECT_EQ(r.err.find("figures"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(work_ / "script.txt"), "b''");
  EXPECT_FALSE(fs::exists(work_ / "r" / "report.md"));
}

// Ctrl-C during the runs (the stand-in sends it to ehagp as it starts, while the runs compute; the signal ehagp
// forwards to it only interrupts its read, which Python resumes): ehagp's lines alone (the envelope warnings and that
// it was interrupted), exit 130, and the script is never told to draw: it reads the pipe's end. The stand-in first
// looks whether the byte is there already (all six runs done before it started, on a loaded machine): then the
// signal came too late to test anything.
TEST_F(EarlyFigureScript, CtrlCDuringReproducesRunsEndsItUntold) {
  const CliResult r = with_script({"reproduce", "--out", "r"}, "open('script.txt', 'w').write(f'{early} {got!r}')\n",
                                  "import select\n"
                                  "signal.signal(signal.SIGINT, lambda *_: None)\n"
                                  "early = bool(select.select([int(a[a.index('--wait-fd') + 1])], [], [], 0)[0])\n"
                                  "os.kill(os.getppid(), signal.SIGINT)\n");
  if (slurp(work_ / "script.txt") == "True b'1'") GTEST_SKIP() << "the runs were done before the stand-in started";
  EXPECT_EQ(slurp(work_ / "script.txt"), "False b''");
  EXPECT_EQ(r.code, 130) << r.err;
  const std::string last = "reproduce: interrupted; the runs finished so far are in r\n";
  ASSERT_GE(r.err.size(), last.size()) << r.err;
  EXPECT_EQ(r.err.substr(r.err.size() - last.size()), last) << r.err;
  EXPECT_EQ(r.err.find("figures"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("Traceback"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(work_ / "r" / "report.md"));
}

}  // namespace
}  // namespace ehagp::test
