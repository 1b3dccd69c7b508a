// Inputs the JSON loaders once got wrong (found by hand or by their fuzzers, tests/fuzz), kept as
// files: tests/data/json/regressions/<loader>/*.json. Each must load or be refused with an
// InputError naming the file; anything else (a library exception, a crash) fails. A fuzzer's
// crash input (build-fuzz/tests/fuzz/crash-*) goes into its loader's folder, and that folder also
// seeds the fuzzer's corpus.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "core/error.h"
#include "core/json.h"
#include "demo/demonstration.h"
#include "inference/scores.h"
#include "tamp/problem_io.h"
#include "tamp/signature.h"
#include "tasks/task_file.h"
#include "world/scene_io.h"

namespace di {
namespace {

using Loader = std::function<void(const Json&, const std::string&)>;

const std::map<std::string, Loader>& loaders() {
  static const std::map<std::string, Loader> m = {
      {"scene", [](const Json& j, const std::string& s) { (void)world::scene_from_json(j, s); }},
      {"problem", [](const Json& j, const std::string& s) { (void)tamp::problem_from_json(j, s); }},
      {"demonstration",
       [](const Json& j, const std::string& s) { (void)demo::demonstration_from_json(j, s); }},
      {"scores",
       [](const Json& j, const std::string& s) {
         (void)inference::parse_scores(j, tamp::standard_signature(), s);
       }},
      {"task",
       [](const Json& j, const std::string& s) { (void)tasks::task_definition_from_json(j, s); }},
  };
  return m;
}

TEST(LoaderRegressions, EveryKeptInputLoadsOrIsAnInputErrorNamingTheFile) {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(DI_SOURCE_DIR) / "tests/data/json/regressions";
  int checked = 0;
  for (const auto& [name, load] : loaders()) {
    ASSERT_TRUE(fs::is_directory(root / name)) << root / name;
    for (const auto& entry : fs::directory_iterator(root / name)) {
      const std::string path = entry.path().string();
      try {
        load(read_json_file(path), path);
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << path << ": not an InputError: " << e.what();
      }
      ++checked;
    }
  }
  EXPECT_GE(checked, 5);
}

}  // namespace
}  // namespace di
