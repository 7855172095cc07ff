// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/import_town.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "loopbench/common/error.h"
#include "loopbench/routes/road_network.h"

#ifndef LOOPBENCH_NETCONVERT
#error "LOOPBENCH_NETCONVERT must name the netconvert executable"
#endif
#ifndef LOOPBENCH_SUMO_HOME
#error "LOOPBENCH_SUMO_HOME must name SUMO's data prefix"
#endif
#ifndef LOOPBENCH_ROUTES_DATA_DIR
#error "LOOPBENCH_ROUTES_DATA_DIR must name routes/data"
#endif

extern char** environ;

namespace loopbench::routes {

namespace {

// The last line of netconvert's log that says "Error", else its last line: the reason to show.
std::string LastError(const std::filesystem::path& log_file) {
  std::ifstream stream(log_file);
  std::string line;
  std::string last;
  std::string error;
  while (std::getline(stream, line)) {
    if (line.empty()) continue;
    last = line;
    // An error line may continue on the next (" In file ...", " At line ...").
    if (line.rfind("Error", 0) == 0 && error.empty()) {
      error = line;
    } else if (!error.empty() && error.size() < 400 && line[0] == ' ') {
      error += ";" + line;
    }
  }
  return error.empty() ? last : error;
}

std::string JsonString(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

// Runs `arguments` with SUMO_HOME set, stdout and stderr into `log_file`; the exit status.
int Run(const std::vector<std::string>& arguments, const std::string& sumo_home,
        const std::filesystem::path& log_file) {
  std::vector<std::string> environment;
  for (char** entry = environ; *entry != nullptr; ++entry) {
    if (std::strncmp(*entry, "SUMO_HOME=", 10) != 0) environment.emplace_back(*entry);
  }
  environment.push_back("SUMO_HOME=" + sumo_home);
  std::vector<char*> argv;
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (const std::string& entry : environment) envp.push_back(const_cast<char*>(entry.c_str()));
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

ImportedTown ImportOpenDrive(const std::filesystem::path& xodr_file,
                             const std::filesystem::path& out_dir) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(xodr_file, error)) {
    throw InputError(xodr_file.string(), "", "file not found");
  }
  std::filesystem::create_directories(out_dir, error);
  if (error) {
    throw InputError(out_dir.string(), "", "cannot create the folder: " + error.message());
  }
  ImportedTown town;
  town.town = xodr_file.stem().string();
  town.net_file = out_dir / (town.town + ".net.xml");
  town.transform_file = out_dir / (town.town + ".transform.json");
  town.log_file = out_dir / (town.town + ".netconvert.log");

  const char* env_home = std::getenv("SUMO_HOME");
  const std::string sumo_home =
      env_home != nullptr && *env_home != '\0' ? env_home : LOOPBENCH_SUMO_HOME;
  const std::filesystem::path type_file =
      std::filesystem::path(LOOPBENCH_ROUTES_DATA_DIR) / "carla_opendrive.typ.xml";
  // CARLA's netconvert_carla.py options, except that its own typemap is replaced by ours and
  // the OpenDRIVE signals are kept as traffic lights (CARLA discards and re-adds them).
  // Offset normalisation stays on: the net's netOffset records it, which is what makes
  // CARLA coordinates recoverable (x_net = x + off.x, y_net = -y + off.y).
  const std::vector<std::string> arguments = {LOOPBENCH_NETCONVERT,
                                              "--opendrive",
                                              std::filesystem::absolute(xodr_file).string(),
                                              "--output-file",
                                              town.net_file.string(),
                                              "--geometry.min-radius.fix",
                                              "--geometry.remove",
                                              "--opendrive.curve-resolution",
                                              "1",
                                              "--opendrive.import-all-lanes",
                                              "--type-files",
                                              type_file.string(),
                                              "--output.original-names"};
  std::filesystem::remove(town.net_file, error);
  const int status = Run(arguments, sumo_home, town.log_file);
  if (status != 0 || !std::filesystem::is_regular_file(town.net_file, error)) {
    const std::string reason = status < 0 ? "cannot run " + std::string(LOOPBENCH_NETCONVERT)
                                          : "netconvert failed (exit " + std::to_string(status) +
                                                "): " + LastError(town.log_file) +
                                                " (log: " + town.log_file.string() + ")";
    throw InputError(xodr_file.string(), "netconvert --opendrive", reason);
  }

  // The net must load with our reader; its offset is the transform.
  const RoadNetwork net = RoadNetwork::Load(town.net_file);
  town.net_offset = net.net_offset();
  std::ofstream out(town.transform_file);
  char offset[96];
  std::snprintf(offset, sizeof offset, "[%.6f, %.6f]", town.net_offset.x, town.net_offset.y);
  out << "{\n"
      << "  \"town\": " << JsonString(town.town) << ",\n"
      << "  \"source\": " << JsonString(std::filesystem::absolute(xodr_file).string()) << ",\n"
      << "  \"net\": " << JsonString(town.net_file.filename().string()) << ",\n"
      << "  \"net_offset\": " << offset << ",\n"
      << "  \"carla_to_net\": \"x_net = x + net_offset[0]; y_net = -y + net_offset[1]\",\n"
      << "  \"net_to_carla\": \"x = x_net - net_offset[0]; y = net_offset[1] - y_net\"\n"
      << "}\n";
  if (!out) throw InputError(town.transform_file.string(), "", "cannot write the file");
  return town;
}

}  // namespace loopbench::routes
