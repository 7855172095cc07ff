// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// The `loopbench` command as a user runs it: exit codes and messages for bad input.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace {

struct CommandResult {
  int exit_code{-1};
  std::string output;  // stdout and stderr
};

CommandResult RunLoopbench(const std::string& arguments) {
  const std::string command =
      std::string(LOOPBENCH_BINARY_DIR) + "/bin/loopbench " + arguments + " 2>&1";
  CommandResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.output += buffer.data();
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("loopbench_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::filesystem::path Write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  std::string RunArgs(const std::filesystem::path& suite) {
    return "run --suite " + suite.string() + " --out " + (dir_ / "out").string();
  }
  /// Nothing was simulated: no route result was written.
  bool NothingWritten() const { return !std::filesystem::exists(dir_ / "out" / "checkpoint.json"); }

  std::filesystem::path dir_;
};

TEST_F(CliTest, HelpListsTheSubcommands) {
  const auto result = RunLoopbench("--help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* word : {"run", "--suite", "--agent", "--out", "towns", "planners"}) {
    EXPECT_NE(result.output.find(word), std::string::npos) << word;
  }
}

TEST_F(CliTest, EachCommandShowsItsOwnHelpAndRunsNothing) {
  const auto run = RunLoopbench("run --suite absent.yaml --help");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("--workers"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("error"), std::string::npos) << run.output;
  const auto table = RunLoopbench("table -h");
  EXPECT_EQ(table.exit_code, 0) << table.output;
  EXPECT_NE(table.output.find("--format"), std::string::npos) << table.output;
}

TEST_F(CliTest, MissingSuiteFileStopsWithItsName) {
  const auto result = RunLoopbench(RunArgs(dir_ / "absent.yaml"));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("absent.yaml"), std::string::npos) << result.output;
  EXPECT_TRUE(NothingWritten());
}

TEST_F(CliTest, MalformedSuiteStopsWithFileAndLine) {
  const auto suite = Write(
      "bad.yaml", "name: x\ntown: town01_grid\nroutes:\n  - id: a\n    keypoints: [[0, 0], [1\n");
  const auto result = RunLoopbench(RunArgs(suite));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("bad.yaml: line "), std::string::npos) << result.output;
  EXPECT_TRUE(NothingWritten());
}

TEST_F(CliTest, MalformedNetStopsWithTheNetFile) {
  Write("broken.net.xml", "<net version=\"1.9\"><edge id=\"e\"><lane id=\"e_0\" ");
  const auto suite = Write(
      "suite.yaml",
      "name: x\ntown: broken.net.xml\nroutes:\n  - id: a\n    keypoints: [[0, 0], [10, 0]]\n");
  const auto result = RunLoopbench(RunArgs(suite));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("broken.net.xml"), std::string::npos) << result.output;
  EXPECT_TRUE(NothingWritten());
}

TEST_F(CliTest, RouteOffTheRoadStopsWithTheKeypoint) {
  const auto suite = Write(
      "suite.yaml",
      "name: x\ntown: town01_grid\nroutes:\n  - id: ok\n    keypoints: [[20, 197], [180, 197]]\n"
      "  - id: lost\n    keypoints: [[20, 197], [100, 100]]\n");
  const auto result = RunLoopbench(RunArgs(suite));
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("suite.yaml:6"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("keypoint 1"), std::string::npos) << result.output;
  EXPECT_TRUE(NothingWritten());  // the good first route was not run either
}

TEST_F(CliTest, UnknownAgentAndOptionAreRefused) {
  const auto suite = Write(
      "suite.yaml",
      "name: x\ntown: town01_grid\nroutes:\n  - id: ok\n    keypoints: [[20, 197], [180, 197]]\n");
  auto result = RunLoopbench(RunArgs(suite) + " --agent nobody");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("expert"), std::string::npos) << result.output;
  result = RunLoopbench("run --frobnicate");
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.output.find("--frobnicate"), std::string::npos) << result.output;
}

}  // namespace
