// `domain-infer evaluate` end to end: a small protocol (two tasks, two object counts, two problems)
// whose results.json, results.csv, SVG figures and report agree; the report opened in headless
// Chromium with every figure drawn; identical rows with 1 and 2 threads and under mpirun -np 2;
// --resume after a killed run; a corrupt results.json refused and left as it was.
#include <cairo.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <thread>

#include "core/error.h"
#include "core/files.h"
#include "core/json.h"
#include "experiments/evaluation_report.h"
#include "experiments/results_file.h"
#include "tests/cli/cli_support.h"
#include "tests/support/csv.h"

namespace di::cli_test {
namespace {

namespace fs = std::filesystem;

// Every experiment and every method, ours-physics included (--physics: fig4's and Table I's
// problems of ours solved in MuJoCo too).
const std::string kSmall =
    "evaluate --experiments fig4,fig5,fig6,table1,scale --tasks stacking,cook-and-plate "
    "--objects 3-4 --problems-per-count 2 --validation-sizes 1,2 --rib-seeds 2 --scale-objects 10 "
    "--physics";

std::string fresh_dir(const std::string& name) {
  const std::string dir = temp_path("evaluate-" + name);
  fs::remove_all(dir);
  return dir;
}

std::vector<Json> comparable_rows(const std::string& dir) {
  std::vector<Json> out;
  for (const Json& row : experiments::read_results(dir + "/results.json").rows)
    out.push_back(experiments::comparable_row(row));
  return out;
}

bool have(const std::string& program) {
  return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

class EvaluateCli : public ::testing::Test {
 protected:
  // The reference run, made once: two threads.
  static void SetUpTestSuite() {
    reference_ = new std::string(fresh_dir("reference"));
    outcome_ = new Outcome(run(kSmall + " --threads 2 --json --out " + *reference_));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*reference_);
    delete reference_;
    delete outcome_;
  }
  static std::string* reference_;
  static Outcome* outcome_;
};
std::string* EvaluateCli::reference_ = nullptr;
Outcome* EvaluateCli::outcome_ = nullptr;
// The same reference run, for the tests of the Release suite only (tests/CMakeLists.txt).
class EvaluateCliSlow : public EvaluateCli {};

TEST_F(EvaluateCli, WritesResultsCsvFiguresAndAReportThatAgree) {
  ASSERT_EQ(outcome_->status, 0) << outcome_->err;
  const Json summary = Json::parse(outcome_->out);
  EXPECT_TRUE(summary["solved"].get<bool>());
  const experiments::ResultsFile results = experiments::read_results(*reference_ + "/results.json");
  ASSERT_EQ(results.rows.size(), summary["rows"].get<std::size_t>());
  EXPECT_EQ(summary["cells"], summary["rows"]);
  std::set<std::string> experiments, methods;
  for (const Json& row : results.rows) {
    experiments.insert(row["experiment"].get<std::string>());
    methods.insert(row["method"].get<std::string>());
  }
  for (const char* e : {"search", "fig4", "fig6", "table1"})
    EXPECT_TRUE(experiments.count(e)) << e;
  for (const std::string& m : experiments::method_names())
    EXPECT_TRUE(methods.count(m)) << m;

  // results.csv: the same rows, field for field.
  const auto csv = test_support::parse_csv(read_file(*reference_ + "/results.csv"));
  ASSERT_EQ(csv.size(), results.rows.size() + 1);
  EXPECT_EQ(csv[0], experiments::result_columns());
  for (std::size_t r = 0; r < results.rows.size(); ++r)
    for (std::size_t k = 0; k < csv[0].size(); ++k) {
      const Json& v = results.rows[r][csv[0][k]];
      const std::string expected = v.is_string()    ? v.get<std::string>()
                                   : v.is_boolean() ? (v.get<bool>() ? "true" : "false")
                                                    : v.dump();
      EXPECT_EQ(csv[r + 1][k], expected) << "row " << r << " " << csv[0][k];
    }

  // Each figure is the one the rows draw, and the report shows every one of them.
  const std::vector<experiments::EvaluationFigure> figures =
      experiments::evaluation_figures(results.rows);
  ASSERT_GE(figures.size(), 4u);
  const std::string html = read_file(*reference_ + "/report.html");
  for (const experiments::EvaluationFigure& f : figures) {
    EXPECT_EQ(read_file(*reference_ + "/" + f.file), f.svg) << f.file;
    EXPECT_NE(html.find(f.file), std::string::npos) << f.file;
  }
  std::size_t images = 0;
  for (auto at = html.find("<img"); at != std::string::npos; at = html.find("<img", at + 1))
    ++images;
  EXPECT_EQ(images, figures.size());
  EXPECT_NE(html.find("Table I"), std::string::npos);
  EXPECT_NE(html.find("test_problems"), std::string::npos);  // the seeds are in the report
}

TEST_F(EvaluateCli, TheReportOpensInChromiumWithEveryFigureDrawn) {
  ASSERT_EQ(outcome_->status, 0) << outcome_->err;
  if (!have("chromium"))
    GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh installs it)";
  const std::string profile = fresh_dir("chromium-profile");
  const std::string chromium =
      "chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync "
      "--user-data-dir=" +
      profile + " ";
  const std::string page = "file://" + *reference_ + "/report.html";
  // The page's own check, after load: how many of its images decoded.
  const std::string dom_file = temp_path("report-dom.html");
  const std::string dom_command =
      "timeout 120 " + chromium + "--dump-dom " + page + " > " + dom_file + " 2>/dev/null";
  ASSERT_EQ(std::system(dom_command.c_str()), 0) << dom_command;
  const std::string dom = read_file(dom_file);
  const std::size_t figures =
      experiments::evaluation_figures(experiments::read_results(*reference_ + "/results.json").rows)
          .size();
  EXPECT_NE(dom.find("data-figures-loaded=\"" + std::to_string(figures) + "/" +
                     std::to_string(figures) + "\""),
            std::string::npos)
      << dom.substr(0, 400);
  // A screenshot: the figures' colours are on the page, not a blank or broken image.
  const std::string png = temp_path("report.png");
  const std::string shot_command = "timeout 120 " + chromium + "--hide-scrollbars " +
                                   "--window-size=1100,7000 --screenshot=" + png + " " + page +
                                   " >/dev/null 2>&1";
  ASSERT_EQ(std::system(shot_command.c_str()), 0) << shot_command;
  cairo_surface_t* image = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS);
  const int width = cairo_image_surface_get_width(image),
            height = cairo_image_surface_get_height(image),
            stride = cairo_image_surface_get_stride(image);
  const unsigned char* data = cairo_image_surface_get_data(image);
  long coloured = 0, ours_blue = 0;
  std::set<int> rows_with_blue;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const unsigned char* p = data + y * stride + 4 * x;  // B, G, R, A
      if (p[0] < 235 || p[1] < 235 || p[2] < 235)
        ++coloured;
      // The palette's blue (ours: 0, 115, 178).
      if (std::abs(p[2] - 0) < 30 && std::abs(p[1] - 115) < 30 && std::abs(p[0] - 178) < 30) {
        ++ours_blue;
        rows_with_blue.insert(y / 50);
      }
    }
  cairo_surface_destroy(image);
  EXPECT_GT(coloured, static_cast<long>(width) * height / 100) << "a blank page";
  EXPECT_GT(ours_blue, 200) << "no figure's lines or bars drawn";
  // Ours is in every figure: blue in as many separate bands of the page as there are figures.
  int bands = 0;
  for (auto it = rows_with_blue.begin(); it != rows_with_blue.end(); ++it)
    bands += it == rows_with_blue.begin() || *std::prev(it) + 1 < *it;
  EXPECT_GE(bands, static_cast<int>(figures));
  fs::remove(png);
  fs::remove(dom_file);
  fs::remove_all(profile);
}

TEST_F(EvaluateCliSlow, RowsAreTheSameWithOneThreadAndUnderMpirun) {
  ASSERT_EQ(outcome_->status, 0) << outcome_->err;
  const std::vector<Json> reference = comparable_rows(*reference_);
  const std::string one = fresh_dir("one-thread");
  const Outcome single = run(kSmall + " --threads 1 --out " + one);
  ASSERT_EQ(single.status, 0) << single.err;
  EXPECT_EQ(comparable_rows(one), reference);
  fs::remove_all(one);

  if (!have("mpirun"))
    GTEST_SKIP() << "mpirun is not installed (scripts/install-deps.sh installs openmpi-bin)";
  const std::string mpi = fresh_dir("mpi");
  // LeakSanitizer (in the sanitized build) reports what MPI keeps until exit.
  const std::string command =
      "mpirun --allow-run-as-root --oversubscribe -np 2 -x "
      "ASAN_OPTIONS=detect_leaks=0 " +
      std::string(DI_BINARY_DIR) + "/domain-infer " + kSmall + " --threads 1 --json --out " + mpi +
      " 2>" + mpi + ".err";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
    out.append(buffer, n);
  const int status = ::pclose(pipe);
  ASSERT_EQ(WEXITSTATUS(status), 0) << read_file(mpi + ".err");
  const Json summary = Json::parse(out);  // rank 0 alone prints
  EXPECT_EQ(summary["processes"], 2);
  EXPECT_EQ(comparable_rows(mpi), reference);
  fs::remove_all(mpi);
  fs::remove(mpi + ".err");
}

// Starts domain-infer with `args` in the background; returns its pid.
pid_t start(const std::string& args, const std::string& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string command =
        "exec " + std::string(DI_BINARY_DIR) + "/domain-infer " + args + " >/dev/null 2>" + err;
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Rows in DIR/results.json once it has at least `at_least` (or -1 after `seconds`).
int wait_for_rows(const std::string& dir, std::size_t at_least, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    try {
      const auto rows = experiments::read_results(dir + "/results.json").rows.size();
      if (rows >= at_least)
        return static_cast<int>(rows);
    } catch (const di::InputError&) {  // not written yet
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return -1;
}

const std::string kLonger =
    "evaluate --experiments fig4 --tasks stacking,sorting --objects 2-9 --problems-per-count 2 "
    "--threads 2";

TEST(EvaluateCliResumeSlow, AKilledRunKeepsItsFileAndResumeFinishesWithoutRedoingCells) {
  for (const int signal : {SIGKILL, SIGINT}) {
    const std::string dir = fresh_dir("killed-" + std::to_string(signal));
    const std::string err = dir + ".err";
    const pid_t pid = start(kLonger + " --out " + dir, err);
    ASSERT_GT(wait_for_rows(dir, 8, 300), 0) << read_file(err);
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (signal == SIGINT && WIFEXITED(status)) {
      // Not finished before the signal: interrupted, exit 3, with what it did saved.
      EXPECT_EQ(WEXITSTATUS(status), 3) << read_file(err);
      EXPECT_NE(read_file(err).find("--resume"), std::string::npos) << read_file(err);
    }
    const std::size_t kept = experiments::read_results(dir + "/results.json").rows.size();
    const Outcome resumed = run(kLonger + " --resume --json --out " + dir);
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    const Json summary = Json::parse(resumed.out);
    EXPECT_EQ(summary["cells_resumed"].get<std::size_t>(), kept);
    EXPECT_EQ(summary["cells_run"].get<std::size_t>() + kept, summary["cells"].get<std::size_t>());
    const experiments::ResultsFile done = experiments::read_results(dir + "/results.json");
    EXPECT_EQ(done.rows.size(), summary["cells"].get<std::size_t>());
    EXPECT_EQ(done.runs.size(), 2u);  // the killed run and the resumed one
    fs::remove_all(dir);
    fs::remove(err);
  }
}

TEST(EvaluateCliResume, ACorruptOrForeignResultsFileIsRefusedAndLeftAsItWas) {
  const std::string dir = fresh_dir("corrupt");
  fs::create_directories(dir);
  const std::string file = dir + "/results.json";
  const std::string args =
      "evaluate --experiments fig4 --tasks painting --objects 2-2 "
      "--problems-per-count 1 --out " +
      dir;
  for (const std::string& text :
       {std::string("{\"format\": \"domain-infer/results@1\", \"rows\": [{"),
        std::string("{\"format\": \"domain-infer/scene@1\"}"), std::string("")}) {
    write_file_atomically(file, text);
    const Outcome r = run(args + " --resume");
    EXPECT_EQ(r.status, 2) << text << ": " << r.err;
    EXPECT_NE(r.err.find("results.json"), std::string::npos) << r.err;
    EXPECT_EQ(read_file(file), text);
  }
  // A valid file: without --resume it is not overwritten; with another protocol, not resumed.
  fs::remove(file);
  ASSERT_EQ(run(args).status, 0);
  const std::string made = read_file(file);
  Outcome r = run(args);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  r = run(args + " --resume --seed 5");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("another protocol"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(file), made);
  r = run(args + " --resume --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(Json::parse(r.out)["cells_run"], 0);
  fs::remove_all(dir);
}

TEST(EvaluateCliFlags, BadValuesAreUsageErrors) {
  expect_usage_error("evaluate --experiments fig9", "fig9");
  expect_usage_error("evaluate --tasks juggling", "juggling");
  expect_usage_error("evaluate --problems-per-count 0", "--problems-per-count");
  expect_usage_error("evaluate --objects 5-3", "5-3");
  expect_usage_error("evaluate --scale-bc telepathic", "--scale-bc");
}

}  // namespace
}  // namespace di::cli_test
