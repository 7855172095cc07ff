// SPDX-FileCopyrightText: 2026 The loopbench authors
// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "loopbench/common/vec2.h"

/// Gap acceptance of the expert (expert_junction.cc): when another actor's predicted path
/// meets the ego's, the ego goes only if, driving off briskly now, its whole length is out of
/// every such meeting place a margin before the actor arrives and after it has left; once it
/// has gone (committed) it keeps going and does not stop inside the meeting place.
namespace loopbench::agents::expert {

/// m/s^2 the ego drives off with once it has accepted a gap (the vehicle model reaches about
/// 3.5 at full throttle from rest, less as it speeds up).
inline constexpr double kGoAcceleration = 3.0;
/// m/s^2 the acceptance assumes: a little less than commanded, for the throttle's fade.
inline constexpr double kGoPlanAcceleration = 2.5;

/// m/s^2 of lateral acceleration in curves while a gap taken from the line (standing) is driven
/// through: a turn across or into a flow is driven briskly, to be out of its way (the usual
/// curve speed keeps 2.5; Bench2Drive's comfort bound is 4.89).
inline constexpr double kBriskCurveLateralAcceleration = 3.5;

/// The state the gap acceptance keeps from tick to tick.
struct GapState {
  bool committed{false};  ///< A gap was accepted: drive off at `acceleration`.
  double until_arc{0.0};  ///< m of route arc the ego's centre must pass to end it.
  /// The ego is moving inside a path that an actor reaches soon: out of it at full pace,
  /// above the speed it would otherwise want.
  bool clearing{false};
  /// m/s^2 the accepted gap is driven at: the drive-off whose timing leaves the most room
  /// before and after the actors it passes between.
  double acceleration{kGoAcceleration};
  double margin{1e9};  ///< s: the time margin the accepted gap was taken with.
  /// m/s the ego keeps at least once in a flow it joined, whose cars do not brake for it.
  double keep_speed{0.0};
  /// Taken standing: curves are driven at kBriskCurveLateralAcceleration until it ends.
  bool brisk_curves{false};
};

/// m/s^2 of the drive-offs the gap acceptance weighs, briskest first: a gap in a stream can
/// open too late for a brisk start and too early for a gentle one.
inline constexpr double kGoAccelerations[] = {3.0, 2.5, 2.0};

/// One predicted moment where an actor's footprint covers the ego's path.
/// `low` and `high` are the route arcs (m) of the first and last place where the ego, its
/// centre there, would overlap the actor.
struct PathOccupancy {
  double time{0.0};  ///< s from now.
  double low{0.0};   ///< m of route arc.
  double high{0.0};  ///< m of route arc.
};

/// Scenario cars that appear at one place (a flow's source, inside the ego's view) one after
/// another and follow one path. The next car is expected no sooner than the shortest headway
/// seen, so a gap that a car not yet there would close is not taken (the ego had driven off
/// into such gaps, stopped again when the car appeared, and lost its run-up).
struct Stream {
  Vec2 source;              ///< m: where its cars appeared.
  double newest_time{0.0};  ///< s when it appeared.
  double min_headway{1e9};  ///< s between appearances: the shortest seen.
  double max_headway{0.0};  ///< s: the longest seen.
  int cars{1};              ///< Appearances seen.
  double speed{0.0};        ///< m/s of its cars, as last seen.
  bool joins{false};        ///< Its path joins the route going the ego's way.
  bool oncoming{false};     ///< Its cars come towards the ego on its road.
  /// By age (kStreamAgeStep s buckets since appearing): the arcs (m) of route its cars cover
  /// then; low > high where they cover none. Learnt from the predictions of its cars.
  std::vector<std::pair<double, double>> profile;
};

inline constexpr double kStreamAgeStep = 0.1;  ///< s: Stream::profile's bucket.

/// Records in the stream's profile where a car of it `age` s old covers the route over its
/// predicted `occupancies` (times from now).
inline void LearnStream(Stream& stream, double age, const std::vector<PathOccupancy>& occupancies) {
  for (const PathOccupancy& o : occupancies) {
    const auto bucket =
        static_cast<size_t>(std::lround(std::max(age + o.time, 0.0) / kStreamAgeStep));
    if (bucket >= stream.profile.size()) stream.profile.resize(bucket + 1, {1e18, -1e18});
    stream.profile[bucket] = {o.low, o.high};
  }
}

/// Where the stream's next cars, not yet there, may cover the route within `horizon` s of
/// `now`: the first no sooner than the shortest headway after the newest car (now, once that
/// is past), the next ones a shortest headway apart. None before two cars have been seen, or
/// once the newest is `pause` s older than the longest headway seen (the stream has ended).
inline std::vector<PathOccupancy> StreamOccupancies(const Stream& stream, double now,
                                                    double horizon, double pause) {
  std::vector<PathOccupancy> occupancies;
  if (stream.cars < 2 || stream.min_headway < kStreamAgeStep) return occupancies;
  if (now - stream.newest_time > stream.max_headway + pause) return occupancies;
  const double first = std::max(stream.newest_time + stream.min_headway - now, 0.0);
  for (double appear = first; appear <= horizon; appear += stream.min_headway) {
    for (size_t k = 0; k < stream.profile.size(); ++k) {
      const auto& [low, high] = stream.profile[k];
      const double time = appear + static_cast<double>(k) * kStreamAgeStep;
      if (time > horizon) break;
      if (low <= high) occupancies.push_back({time, low, high});
    }
  }
  std::sort(occupancies.begin(), occupancies.end(),
            [](const PathOccupancy& a, const PathOccupancy& b) { return a.time < b.time; });
  return occupancies;
}

inline constexpr double kGoProfileStep = 0.1;  ///< s between GoProfile entries.

/// How far the ego's centre gets when it drives off now: arc (m) at kGoProfileStep s
/// intervals, accelerating at kGoPlanAcceleration up to the speed it may have at each place.
struct GoProfile {
  std::vector<double> arc;  ///< m of route arc at i * kGoProfileStep s from now.
  /// m of arc at `time` s from now (interpolated; clamped to the table's ends).
  double At(double time) const {
    if (arc.empty()) return 0.0;
    const double k = std::max(time, 0.0) / kGoProfileStep;
    const auto i = static_cast<size_t>(k);
    if (i + 1 >= arc.size()) return arc.back();
    return arc[i] + (k - static_cast<double>(i)) * (arc[i + 1] - arc[i]);
  }
};

/// The ego's drive-off from arc `s_ego` m at `speed` m/s over `duration` s at `acceleration`
/// m/s^2, its speed capped by `cap(s)` (m/s at route arc s): the speed the planner will want
/// there.
template <typename Cap>
GoProfile DriveOff(double s_ego, double speed, double duration, const Cap& cap,
                   double acceleration = kGoPlanAcceleration) {
  GoProfile profile;
  double s = s_ego;
  double v = std::max(speed, 0.0);
  for (double t = 0.0; t <= duration + 1e-9; t += kGoProfileStep) {
    profile.arc.push_back(s);
    const double v_next = std::min(v + acceleration * kGoProfileStep, cap(s));
    s += 0.5 * (v + v_next) * kGoProfileStep;
    v = v_next;
  }
  return profile;
}

/// The first predicted time (s) at which the ego's centre, driving off as `go` says, is within
/// `margin` s of an occupancy; negative when there is none.
inline double FirstConflict(const std::vector<PathOccupancy>& occupancies, const GoProfile& go,
                            double margin) {
  for (const PathOccupancy& o : occupancies) {
    // Where the ego's centre is over [time - margin, time + margin].
    const double rear = go.At(o.time - margin);
    const double front = go.At(o.time + margin);
    if (rear <= o.high && front >= o.low) return o.time;
  }
  return -1.0;
}

/// The smallest time (s) between an occupancy and the ego's centre being within its arcs,
/// driving off as `go` says: FirstConflict finds a conflict exactly when this is below its
/// margin. 0 when the ego would be there at the same time; 1e9 when there is no occupancy.
inline double TimeClearance(const std::vector<PathOccupancy>& occupancies, const GoProfile& go) {
  double clearance = 1e9;
  const auto time_at = [&go](double arc) {  // s when the centre first reaches `arc`
    for (size_t i = 0; i < go.arc.size(); ++i) {
      if (go.arc[i] < arc) continue;
      if (i == 0) return 0.0;
      const double span = go.arc[i] - go.arc[i - 1];
      const double k = span > 1e-9 ? (arc - go.arc[i - 1]) / span : 1.0;
      return (static_cast<double>(i - 1) + k) * kGoProfileStep;
    }
    return 1e9;
  };
  for (const PathOccupancy& o : occupancies) {
    const double enter = time_at(o.low);
    const double leave = time_at(o.high);
    if (o.time < enter) {
      clearance = std::min(clearance, enter - o.time);
    } else if (o.time > leave) {
      clearance = std::min(clearance, o.time - leave);
    } else {
      return 0.0;
    }
  }
  return clearance;
}

/// A rectangle: centre, unit heading, half length (along the heading) and half width (m).
struct Box {
  Vec2 centre;
  Vec2 forward{1.0, 0.0};
  double half_length{0.0};
  double half_width{0.0};
};

/// Whether two rectangles overlap (separating axes).
inline bool Overlap(const Box& a, const Box& b) {
  const Vec2 d = b.centre - a.centre;
  const Vec2 a_left{-a.forward.y, a.forward.x};
  const Vec2 b_left{-b.forward.y, b.forward.x};
  for (const Vec2 axis : {a.forward, a_left, b.forward, b_left}) {
    const double ra =
        a.half_length * std::abs(Dot(a.forward, axis)) + a.half_width * std::abs(Dot(a_left, axis));
    const double rb =
        b.half_length * std::abs(Dot(b.forward, axis)) + b.half_width * std::abs(Dot(b_left, axis));
    if (std::abs(Dot(d, axis)) > ra + rb) return false;
  }
  return true;
}

}  // namespace loopbench::agents::expert
