#include "autograsp/common/data_root.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace autograsp {
namespace {

namespace fs = std::filesystem;

TEST(DataRootTest, EnvironmentFirstThenSourceTreeThenInstalled) {
  const fs::path source = fs::path(::testing::TempDir()) / "data_root_test_source";
  fs::remove_all(source);
  const std::string installed = "/nonexistent/share/autograsp";
  // No source tree: the installed folder.
  EXPECT_EQ(ChooseDataRoot(nullptr, source.string(), installed), installed);
  EXPECT_EQ(ChooseDataRoot(nullptr, "", installed), installed);
  // A folder without models/robots is not a source tree.
  fs::create_directories(source / "models");
  EXPECT_EQ(ChooseDataRoot(nullptr, source.string(), installed), installed);
  fs::create_directories(source / "models" / "robots");
  EXPECT_EQ(ChooseDataRoot(nullptr, source.string(), installed), source.string());
  EXPECT_EQ(ChooseDataRoot("", source.string(), installed), source.string());
  // The environment wins, even over a source tree.
  EXPECT_EQ(ChooseDataRoot("/opt/my_data", source.string(), installed), "/opt/my_data");
  fs::remove_all(source);
}

TEST(DataRootTest, BuildTreeFindsItsSources) {
  // The tests run from the build tree, whose sources hold models/robots.
  ASSERT_FALSE(SourceDataRoot().empty());
  EXPECT_TRUE(fs::is_directory(fs::path(SourceDataRoot()) / "models" / "robots"));
  EXPECT_FALSE(InstalledDataRoot().empty());
  EXPECT_EQ(ChooseDataRoot(nullptr, SourceDataRoot(), InstalledDataRoot()), SourceDataRoot());
}

}  // namespace
}  // namespace autograsp
