// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/scenarios/suite.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"

namespace loopbench::scenarios {
namespace {

class SuiteFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("loopbench_suite_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "tiny.net.xml") << "<net/>";  // only its existence matters here
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& text) {
    const auto file = dir_ / "suite.yaml";
    std::ofstream(file) << text;
    return file;
  }

  /// The message of the InputError that loading `text` throws.
  std::string ErrorOf(const std::string& text) {
    try {
      LoadSuite(Write(text));
    } catch (const InputError& error) {
      return error.what();
    }
    ADD_FAILURE() << "expected an InputError for:\n" << text;
    return "";
  }

  std::filesystem::path dir_;
};

constexpr const char* kValidSuite = R"(name: tiny
town: tiny.net.xml
seed: 7
background_vehicles: 5
routes:
  - id: a
    keypoints: [[0, 0], [100, 0]]
  - id: b
    keypoints: [[0, 0], [0, 100], [50, 100]]
    background_vehicles: 0
    actors:
      - {kind: vehicle, pose: [50, 0, 180], size: [4.0, 1.8], speed: 8, trigger_distance: 30}
)";

TEST_F(SuiteFileTest, ReadsRoutesActorsAndDerivesDistinctSeeds) {
  const Suite suite = LoadSuite(Write(kValidSuite));
  EXPECT_EQ(suite.name, "tiny");
  ASSERT_EQ(suite.episodes.size(), 2u);
  EXPECT_EQ(suite.episodes[0].background_vehicles, 5);
  EXPECT_EQ(suite.episodes[1].background_vehicles, 0);
  EXPECT_EQ(suite.episodes[1].keypoints.size(), 3u);
  ASSERT_EQ(suite.episodes[1].actors.size(), 1u);
  EXPECT_NEAR(suite.episodes[1].actors[0].pose.heading, 3.14159265, 1e-6);
  EXPECT_EQ(suite.episodes[1].actors[0].speed, 8.0);
  EXPECT_NE(suite.episodes[0].seed, suite.episodes[1].seed);
  EXPECT_EQ(suite.episodes[1].index, 1);
  // The same file gives the same seeds.
  EXPECT_EQ(LoadSuite(suite.file).episodes[0].seed, suite.episodes[0].seed);
}

TEST_F(SuiteFileTest, UnknownKeyIsAnErrorWithLineAndColumn) {
  const std::string message = ErrorOf(R"(name: tiny
town: tiny.net.xml
routes:
  - id: a
    keypoints: [[0, 0], [100, 0]]
    speed_limit: 3
)");
  EXPECT_NE(message.find("suite.yaml: line 6:5"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown key 'speed_limit'"), std::string::npos) << message;
}

TEST_F(SuiteFileTest, MalformedYamlNamesTheLine) {
  const std::string message = ErrorOf("name: tiny\nroutes: [\n");
  EXPECT_NE(message.find("malformed YAML"), std::string::npos) << message;
  EXPECT_NE(message.find("line "), std::string::npos) << message;
}

TEST_F(SuiteFileTest, BadValuesAreNamed) {
  EXPECT_NE(ErrorOf("name: t\ntown: tiny.net.xml\nroutes:\n  - id: a\n    keypoints: [[0, 0]]\n")
                .find("at least two keypoints"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("name: t\ntown: tiny.net.xml\nroutes:\n  - id: a\n    keypoints: [[0, x], [1, 1]]\n")
          .find("must be a number"),
      std::string::npos);
  EXPECT_NE(
      ErrorOf("name: t\ntown: tiny.net.xml\nroutes:\n  - id: a\n    keypoints: [[0, 0], [1, 1]]\n"
              "  - id: a\n    keypoints: [[0, 0], [1, 1]]\n")
          .find("duplicate route id 'a'"),
      std::string::npos);
  EXPECT_NE(ErrorOf("name: t\ntown: tiny.net.xml\nroutes:\n  - keypoints: [[0, 0], [1, 1]]\n")
                .find("missing the key 'id'"),
            std::string::npos);
}

TEST_F(SuiteFileTest, UnknownTownIsRefused) {
  const std::string message =
      ErrorOf("name: t\ntown: atlantis\nroutes:\n  - id: a\n    keypoints: [[0, 0], [1, 1]]\n");
  EXPECT_NE(message.find("line 2"), std::string::npos) << message;
  EXPECT_NE(message.find("atlantis"), std::string::npos) << message;
}

TEST_F(SuiteFileTest, CriteriaProfileReachesEveryRouteAndUnknownOnesAreRefused) {
  const Suite plain = LoadSuite(Write(kValidSuite));
  EXPECT_EQ(plain.episodes[0].criteria_profile, "bench2drive");
  const Suite dos =
      LoadSuite(Write(std::string(kValidSuite).replace(0, 10, "name: tiny\ncriteria: dos")));
  ASSERT_EQ(dos.episodes.size(), 2u);
  EXPECT_EQ(dos.episodes[1].criteria_profile, "dos");
  const std::string message =
      ErrorOf(std::string(kValidSuite).replace(0, 10, "name: tiny\ncriteria: carla"));
  EXPECT_NE(message.find("unknown criteria profile 'carla'"), std::string::npos) << message;
  EXPECT_NE(message.find("line 2"), std::string::npos) << message;
}

TEST_F(SuiteFileTest, MissingFileIsRefused) {
  EXPECT_THROW(LoadSuite(dir_ / "nope.yaml"), InputError);
  EXPECT_THROW(ResolveSuite("no_such_suite"), InputError);
}

}  // namespace
}  // namespace loopbench::scenarios
