// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
// `loopbench merge`: the shards of a run (`run --shard k/N`) joined into one results folder.
#include <iostream>

#include "loopbench/common/error.h"
#include "loopbench/runner/suite_runner.h"

#include "command.h"

namespace loopbench::apps {
namespace {

int Merge(const Arguments& args) {
  runner::MergeOptions options;
  bool have_out = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--out") {
      options.out_dir = FlagValue(args, &i);
      have_out = true;
    } else if (arg == "--overwrite") {
      options.overwrite = true;
    } else if (arg == "--force") {
      options.force = true;
    } else if (!arg.empty() && arg[0] == '-') {
      throw InputError("command line", arg, "unknown option of 'merge' (see loopbench --help)");
    } else {
      options.shard_dirs.emplace_back(arg);
    }
  }
  if (!have_out) throw InputError("command line", "merge", "needs --out DIR");
  if (options.shard_dirs.empty()) throw InputError("command line", "merge", "needs shard folders");
  const auto summary = runner::MergeShards(options);
  std::cout << summary.table_markdown << "\nResults: " << options.out_dir.string() << "\n";
  return kExitOk;
}

}  // namespace

LOOPBENCH_COMMAND(merge, "merge",
                  "merge DIR... --out DIR [--overwrite] [--force]\n"
                  "    Joins the results folders of 'run --shard k/N' into the files one run "
                  "writes.\n"
                  "    --overwrite  replace a run already in --out\n"
                  "    --force      merge with shards or routes missing (they count 0)",
                  Merge);

}  // namespace loopbench::apps
