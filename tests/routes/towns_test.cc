// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "loopbench/routes/towns.h"

#include <cstdlib>

#include <gtest/gtest.h>

#include "loopbench/common/error.h"
#include "loopbench/routes/road_network.h"

#include "test_util.h"

namespace loopbench::routes {
namespace {

TEST(Towns, ResolvesTheBuiltInTownAndLoadsIt) {
  const std::vector<std::string> names = BuiltInTownNames();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "town01_grid");
  const std::filesystem::path file = ResolveTown("town01_grid");
  EXPECT_TRUE(std::filesystem::is_regular_file(file)) << file;
  const RoadNetwork net = RoadNetwork::Load(file);
  // 3x3 junctions 200 m apart: the net spans about 400 m x 400 m.
  double min_x = 1e9, max_x = -1e9;
  for (const Lane& lane : net.lanes()) {
    for (const Vec2 p : lane.shape) {
      min_x = std::min(min_x, p.x);
      max_x = std::max(max_x, p.x);
    }
  }
  EXPECT_NEAR(max_x - min_x, 400.0, 30.0);
}

TEST(Towns, AFileIsReturnedAsItIs) {
  const std::filesystem::path file = testing::Town01GridNet();
  EXPECT_EQ(ResolveTown(file.string()), file);
}

TEST(Towns, EnvironmentFolderComesFirst) {
  const std::filesystem::path folder =
      testing::WriteTempFile("town01_grid.net.xml", "<net/>").parent_path();
  ::setenv("LOOPBENCH_TOWNS_DIR", folder.c_str(), 1);
  EXPECT_EQ(ResolveTown("town01_grid"), folder / "town01_grid.net.xml");
  ::unsetenv("LOOPBENCH_TOWNS_DIR");
  EXPECT_EQ(ResolveTown("town01_grid"), testing::Town01GridNet());
}

TEST(Towns, UnknownNameListsTheBuiltInTowns) {
  try {
    ResolveTown("Town99");
    FAIL() << "unknown town accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("town01_grid"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("Town99"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace loopbench::routes
