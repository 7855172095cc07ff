// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include <map>

#include <gtest/gtest.h>

#include "loopbench/metrics/criteria.h"

#include "trace_builders.h"

namespace loopbench::metrics {
namespace {

using testing::AddContact;
using testing::DriveStraight;
using testing::StraightHeader;

struct Contact {
  std::uint32_t id;
  ActorKind kind;
};

/// Drives 5 m/s along a 300 m route for 20 s with the given contacts at the given tick numbers.
RouteRecord DriveWithContacts(const std::multimap<int, Contact>& contacts, double speed = 5.0) {
  Trace trace{StraightHeader(300.0), DriveStraight(0.0, speed, 400)};
  for (const auto& [tick_number, contact] : contacts) {
    AddContact(trace.ticks[static_cast<std::size_t>(tick_number - 1)], contact.id, contact.kind);
  }
  return EvaluateTrace(trace);
}

std::size_t Count(const RouteRecord& record, const char* key) {
  return record.infractions.at(key).size();
}

TEST(Collisions, OneVehicleCollisionIsPenalisedAndDescribed) {
  const RouteRecord record = DriveWithContacts({{41, {12, ActorKind::kVehicle}}});
  ASSERT_EQ(Count(record, "collisions_vehicle"), 1u);
  // Tick 41 is at x = 40 * 0.25 = 10 m.
  EXPECT_EQ(record.infractions.at("collisions_vehicle")[0],
            "Agent collided against object with type=vehicle and id=12 at (x=10.0, y=0.0, z=0.0)");
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.6);
  EXPECT_EQ(record.status, "Failed");
}

TEST(Collisions, PenaltiesPerKind) {
  EXPECT_DOUBLE_EQ(DriveWithContacts({{41, {3, ActorKind::kPedestrian}}}).score_penalty, 0.5);
  const RouteRecord layout = DriveWithContacts({{41, {0, ActorKind::kStatic}}});
  EXPECT_DOUBLE_EQ(layout.score_penalty, 0.65);
  EXPECT_EQ(Count(layout, "collisions_layout"), 1u);
  EXPECT_EQ(Count(DriveWithContacts({{41, {3, ActorKind::kPedestrian}}}), "collisions_pedestrian"),
            1u);
}

TEST(Collisions, SlowEgoIsNotAtFault) {
  const RouteRecord record = DriveWithContacts({{41, {12, ActorKind::kVehicle}}}, 0.05);
  EXPECT_EQ(Count(record, "collisions_vehicle"), 0u);
  EXPECT_DOUBLE_EQ(record.score_penalty, 1.0);
}

TEST(Collisions, SameActorWithinFiveSecondsIsIgnored) {
  // 3 s (60 ticks, 15 m) later: outside the radius, but the same id.
  const RouteRecord record =
      DriveWithContacts({{41, {12, ActorKind::kVehicle}}, {101, {12, ActorKind::kVehicle}}});
  EXPECT_EQ(Count(record, "collisions_vehicle"), 1u);
}

TEST(Collisions, SameActorAfterFiveSecondsCountsAgain) {
  // 6 s (120 ticks) later.
  const RouteRecord record =
      DriveWithContacts({{41, {12, ActorKind::kVehicle}}, {161, {12, ActorKind::kVehicle}}});
  EXPECT_EQ(Count(record, "collisions_vehicle"), 2u);
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.36);
}

TEST(Collisions, AnotherActorWithinFiveMetresIsIgnored) {
  // 0.5 s (2.5 m) later, a different vehicle: inside the radius of the last one.
  const RouteRecord near =
      DriveWithContacts({{41, {12, ActorKind::kVehicle}}, {51, {13, ActorKind::kVehicle}}});
  EXPECT_EQ(Count(near, "collisions_vehicle"), 1u);
  // 1.2 s (6 m) later the ego has left the radius: counted.
  const RouteRecord far =
      DriveWithContacts({{41, {12, ActorKind::kVehicle}}, {65, {13, ActorKind::kVehicle}}});
  EXPECT_EQ(Count(far, "collisions_vehicle"), 2u);
}

TEST(Collisions, RadiusAppliesAcrossKinds) {
  const RouteRecord record =
      DriveWithContacts({{41, {12, ActorKind::kVehicle}}, {43, {0, ActorKind::kStatic}}});
  EXPECT_EQ(Count(record, "collisions_vehicle"), 1u);
  EXPECT_EQ(Count(record, "collisions_layout"), 0u);
}

TEST(Collisions, StaticObjectsAreNotFilteredById) {
  // 1.5 s (7.5 m) apart, same static id 0, outside the radius: both count.
  const RouteRecord record =
      DriveWithContacts({{41, {0, ActorKind::kStatic}}, {71, {0, ActorKind::kStatic}}});
  EXPECT_EQ(Count(record, "collisions_layout"), 2u);
  EXPECT_DOUBLE_EQ(record.score_penalty, 0.4225);
  // The same for a vehicle id would be filtered.
  const RouteRecord vehicles =
      DriveWithContacts({{41, {5, ActorKind::kVehicle}}, {71, {5, ActorKind::kVehicle}}});
  EXPECT_EQ(Count(vehicles, "collisions_vehicle"), 1u);
}

}  // namespace
}  // namespace loopbench::metrics
