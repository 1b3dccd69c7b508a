#include "core/data_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace {

// Sets or unsets DI_DATA_DIR for one test and puts back whatever the test run had.
class DataDirEnvironment {
 public:
  explicit DataDirEnvironment(const char* value) {
    if (const char* before = std::getenv("DI_DATA_DIR"))
      before_ = before;
    if (value)
      ::setenv("DI_DATA_DIR", value, 1);
    else
      ::unsetenv("DI_DATA_DIR");
  }
  ~DataDirEnvironment() {
    if (before_)
      ::setenv("DI_DATA_DIR", before_->c_str(), 1);
    else
      ::unsetenv("DI_DATA_DIR");
  }
  DataDirEnvironment(const DataDirEnvironment&) = delete;
  DataDirEnvironment& operator=(const DataDirEnvironment&) = delete;

 private:
  std::optional<std::string> before_;
};

const std::string kSourceData = std::string(DI_SOURCE_DIR) + "/data";

TEST(DataDir, DefaultIsTheSourceTreesData) {
  const DataDirEnvironment unset(nullptr);
  EXPECT_EQ(di::data_dir(), kSourceData);
  EXPECT_EQ(di::data_path("robots/panda.urdf"), kSourceData + "/robots/panda.urdf");
  EXPECT_TRUE(std::filesystem::is_regular_file(di::data_path("robots/panda.urdf")));
}

TEST(DataDir, EnvironmentVariableIsHonoured) {
  const DataDirEnvironment set("/somewhere/else");
  EXPECT_EQ(di::data_dir(), "/somewhere/else");
  EXPECT_EQ(di::data_path("domains/stacking.pddl"), "/somewhere/else/domains/stacking.pddl");
}

TEST(DataDir, EmptyEnvironmentVariableMeansTheDefault) {
  const DataDirEnvironment empty("");
  EXPECT_EQ(di::data_dir(), kSourceData);
}

TEST(DataDir, EveryCallReadsTheEnvironment) {
  const DataDirEnvironment unset(nullptr);
  EXPECT_EQ(di::data_dir(), kSourceData);
  {
    const DataDirEnvironment set("relative/data");
    EXPECT_EQ(di::data_path("models/relevance.pt"), "relative/data/models/relevance.pt");
  }
  EXPECT_EQ(di::data_dir(), kSourceData);
}

}  // namespace
