// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#include "contact_detector.h"

#include <algorithm>
#include <map>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wold-style-cast"
#include <box2d/box2d.h>
#pragma GCC diagnostic pop

#include "loopbench/common/time.h"

namespace loopbench::sim {
namespace {

// User data of the ego body; actors carry their ActorId value (never 0).
constexpr std::uintptr_t kEgoTag = 0;

std::uintptr_t TagOf(b2Fixture* fixture) { return fixture->GetBody()->GetUserData().pointer; }

// Collects the actors whose sensor overlap with the ego began during b2World::Step.
class BeginListener : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override {
    const std::uintptr_t a = TagOf(contact->GetFixtureA());
    const std::uintptr_t b = TagOf(contact->GetFixtureB());
    // Contacts between two non-ego actors are not ours to report.
    if (a == kEgoTag && b != kEgoTag) begun.push_back(static_cast<std::uint32_t>(b));
    if (b == kEgoTag && a != kEgoTag) begun.push_back(static_cast<std::uint32_t>(a));
  }
  std::vector<std::uint32_t> begun;
};

struct BodyRecord {
  b2Body* body{nullptr};
  double length{0.0};
  double width{0.0};
};

}  // namespace

struct ContactDetector::Impl {
  explicit Impl(Vec2 o) : origin(o), world(b2Vec2(0.0f, 0.0f)) {
    world.SetContactListener(&listener);
  }

  // Creates a dynamic, never-sleeping body: Box2D 2.4.1 makes no contact between kinematic
  // bodies, nor while a body sleeps (DESIGN.md, Contacts).
  b2Body* CreateBody(std::uintptr_t tag) {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.allowSleep = false;
    def.awake = true;
    def.gravityScale = 0.0f;
    def.userData.pointer = tag;
    b2Body* body = world.CreateBody(&def);
    body->SetSleepingAllowed(false);
    return body;
  }

  // (Re)builds the body's single sensor box when its size changed.
  static void Shape(BodyRecord* record, double length, double width) {
    if (record->length == length && record->width == width && record->body->GetFixtureList())
      return;
    if (b2Fixture* old = record->body->GetFixtureList()) record->body->DestroyFixture(old);
    b2PolygonShape box;
    box.SetAsBox(static_cast<float>(0.5 * length), static_cast<float>(0.5 * width));
    b2FixtureDef fixture;
    fixture.shape = &box;
    fixture.isSensor = true;
    fixture.density = 1.0f;
    record->body->CreateFixture(&fixture);
    record->length = length;
    record->width = width;
  }

  void Place(BodyRecord* record, const Footprint& footprint) {
    Shape(record, footprint.length, footprint.width);
    const Vec2 local = footprint.pose.position - origin;
    record->body->SetTransform(b2Vec2(static_cast<float>(local.x), static_cast<float>(local.y)),
                               static_cast<float>(footprint.pose.heading));
    record->body->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
    record->body->SetAngularVelocity(0.0f);
    record->body->SetAwake(true);
  }

  Vec2 origin;
  b2World world;
  BeginListener listener;
  BodyRecord ego;
  std::map<std::uint32_t, BodyRecord> actors;  // ordered: creation and removal are deterministic
};

ContactDetector::ContactDetector(Vec2 origin) : impl_(std::make_unique<Impl>(origin)) {
  impl_->ego.body = impl_->CreateBody(kEgoTag);
}

ContactDetector::~ContactDetector() = default;

std::vector<ActorId> ContactDetector::Update(const Footprint& ego,
                                             const std::vector<Footprint>& actors) {
  Impl& impl = *impl_;
  impl.Place(&impl.ego, ego);

  // Remove bodies of actors that are gone (their ended contacts are of no interest).
  std::map<std::uint32_t, const Footprint*> wanted;
  for (const Footprint& footprint : actors) wanted[footprint.id.value] = &footprint;
  for (auto it = impl.actors.begin(); it != impl.actors.end();) {
    if (wanted.count(it->first) == 0) {
      impl.world.DestroyBody(it->second.body);
      it = impl.actors.erase(it);
    } else {
      ++it;
    }
  }
  for (const auto& [value, footprint] : wanted) {
    auto [it, inserted] = impl.actors.try_emplace(value);
    if (inserted) it->second.body = impl.CreateBody(value);
    impl.Place(&it->second, *footprint);
  }

  // One step finds new pairs and updates touching states; sensors exert no forces.
  impl.listener.begun.clear();
  impl.world.Step(static_cast<float>(kTickSeconds), 1, 1);

  std::vector<std::uint32_t> begun = impl.listener.begun;
  std::sort(begun.begin(), begun.end());
  begun.erase(std::unique(begun.begin(), begun.end()), begun.end());
  std::vector<ActorId> result;
  result.reserve(begun.size());
  for (const std::uint32_t value : begun) result.push_back(ActorId{value});
  return result;
}

}  // namespace loopbench::sim
