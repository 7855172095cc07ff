// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "contact_detector.h"

#include <gtest/gtest.h>

namespace loopbench::sim {
namespace {

// Far from the origin of the net, as in a large town: re-centring keeps Box2D's floats exact.
constexpr Vec2 kOrigin{52000.0, -31000.0};

Footprint Ego(double x) {
  return Footprint{ActorId{}, ActorKind::kVehicle, {{kOrigin.x + x, kOrigin.y}, 0.0}, 4.89, 2.12};
}
Footprint Car(std::uint32_t id, double x, double y = 0.0) {
  return Footprint{
      ActorId{id}, ActorKind::kVehicle, {{kOrigin.x + x, kOrigin.y + y}, 0.0}, 4.5, 1.9};
}

TEST(ContactDetectorTest, ReportsAnOverlapOnceUntilItEnds) {
  ContactDetector detector(kOrigin);
  EXPECT_TRUE(detector.Update(Ego(0.0), {Car(3, 20.0)}).empty());
  // Overlapping: reported once.
  EXPECT_EQ(detector.Update(Ego(0.0), {Car(3, 4.0)}), std::vector<ActorId>{ActorId{3}});
  for (int i = 0; i < 10; ++i) {
    EXPECT_TRUE(detector.Update(Ego(0.0), {Car(3, 4.0 - 0.1 * i)}).empty()) << i;
  }
  // Separated, then touching again: a new contact.
  EXPECT_TRUE(detector.Update(Ego(0.0), {Car(3, 4.8)}).empty());
  EXPECT_EQ(detector.Update(Ego(0.0), {Car(3, 4.6)}), std::vector<ActorId>{ActorId{3}});
}

TEST(ContactDetectorTest, SortsByIdAndIgnoresActorPairs) {
  ContactDetector detector(kOrigin);
  // Actors 7 and 2 overlap the ego; 5 and 9 overlap only each other.
  const std::vector<ActorId> begun =
      detector.Update(Ego(0.0), {Car(7, 4.0), Car(2, -4.0), Car(5, 30.0), Car(9, 31.0)});
  EXPECT_EQ(begun, (std::vector<ActorId>{ActorId{2}, ActorId{7}}));
}

TEST(ContactDetectorTest, SeesAMovingEgoAndNewAndRemovedActors) {
  ContactDetector detector(kOrigin);
  EXPECT_TRUE(detector.Update(Ego(0.0), {Car(1, 10.0, 0.5)}).empty());
  // The ego drives into the parked car.
  EXPECT_EQ(detector.Update(Ego(5.5), {Car(1, 10.0, 0.5)}), std::vector<ActorId>{ActorId{1}});
  // A new actor appears overlapping; the old one stays in contact, unreported.
  EXPECT_EQ(detector.Update(Ego(5.5), {Car(1, 10.0, 0.5), Car(4, 5.5, 1.0)}),
            std::vector<ActorId>{ActorId{4}});
  // Removing and re-adding actor 4 in place counts as a new contact.
  EXPECT_TRUE(detector.Update(Ego(5.5), {Car(1, 10.0, 0.5)}).empty());
  EXPECT_EQ(detector.Update(Ego(5.5), {Car(1, 10.0, 0.5), Car(4, 5.5, 1.0)}),
            std::vector<ActorId>{ActorId{4}});
}

TEST(ContactDetectorTest, RotatedBoxesUseTheirFootprint) {
  ContactDetector detector(kOrigin);
  // A car crossing in front, turned 90 degrees: its half-width is along x.
  Footprint crossing = Car(6, 3.5);
  crossing.pose.heading = 1.5707963267948966;
  EXPECT_TRUE(detector.Update(Ego(0.0), {crossing}).empty());  // 2.445 + 0.95 < 3.5
  crossing.pose.position.x = kOrigin.x + 3.3;
  EXPECT_EQ(detector.Update(Ego(0.0), {crossing}), std::vector<ActorId>{ActorId{6}});
}

}  // namespace
}  // namespace loopbench::sim
