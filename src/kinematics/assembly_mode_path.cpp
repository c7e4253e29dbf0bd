/// @file assembly_mode_path.cpp
#include "kinematics/assembly_mode_path.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "kinematics/mechanism_clearance.hpp"
#include "kinematics/path.hpp"

namespace loci {
namespace {

/// The followed mode at one instant: its pose, the working mode in which it has the actuators
/// there, and det D_ω of the legs as they set them.
struct Followed {
  PoseVector coordinates;
  Pose pose;
  std::string workingMode;
  double detDOmega = std::numeric_limits<double>::quiet_NaN();
};

/// The mode at `coordinates` with `actuators`. Where no working mode gives the actuators back to
/// 1e-6 (a leg free, or forward kinematics' rounding), `before`'s is kept, so that the following
/// always compares like with like.
Followed followedAt(const Mechanism& m, const Parametrisation& c, const PoseVector& coordinates,
                    const PoseVector& actuators, const std::string& before = "") {
  Followed f{coordinates, m.poseOf(c, coordinates).pose, "", {}};
  if (m.workingMode().empty()) {
    f.detDOmega = m.kinematics(f.pose).detDOmega;
    return f;
  }
  f.workingMode = workingModeWith(m, f.pose, actuators, 1e-6).value_or(before);
  if (!f.workingMode.empty())
    f.detDOmega = m.inWorkingMode(f.workingMode)->kinematics(f.pose).detDOmega;
  return f;
}

/// The distance between two poses that the following compares: the geodesic angle between the
/// orientations (radians, from ‖A − B‖_F = 2√2 sin(angle / 2)) and the positions' distance in
/// characteristic lengths.
double poseDistance(const Mechanism& m, const Pose& a, const Pose& b) {
  const double turn =
      2 * std::asin(std::min(1.0, (a.rotation - b.rotation).norm() / (2 * std::sqrt(2.0))));
  return turn + (a.position - b.position).norm() / m.characteristicLength();
}

/// The assembly mode of `actuators` nearest `from`, and how far it and the next nearest are.
struct Nearest {
  std::optional<PoseVector> coordinates;
  double distance = std::numeric_limits<double>::infinity();
  double second = std::numeric_limits<double>::infinity();
};

Nearest nearestMode(const Mechanism& m, const Parametrisation& c, const PoseVector& actuators,
                    const Pose& from, double t) {
  Nearest n;
  std::vector<PoseVector> modes;
  try {
    modes = m.assemblyModes(c, actuators);
  } catch (const std::runtime_error& e) {  // a continuum of poses: say where
    char when[32];
    std::snprintf(when, sizeof when, "%.10g", t);
    throw std::runtime_error("at t = " + std::string(when) + ": " + e.what());
  }
  for (const PoseVector& q : modes) {
    const double d = poseDistance(m, from, m.poseOf(c, q).pose);
    if (d < n.distance) {
      n.second = n.distance;
      n.distance = d;
      n.coordinates = q;
    } else {
      n.second = std::min(n.second, d);
    }
  }
  return n;
}

PoseVector actuatorsAlong(const ActuatorRow& a, const ActuatorRow& b, double t) {
  return a.actuators + (t - a.t) / (b.t - a.t) * (b.actuators - a.actuators);
}

/// The instant between `lowT` and `highT` where `same(before, f)` stops holding along the followed
/// mode (`before` the mode at lowT, `after` at highT), bisected to 1e-9 in t, each midpoint's mode
/// the one nearest the last on the low side; the mode on the high side of it in `at`.
template <typename Same>
double bisect(const Mechanism& m, const Parametrisation& c, const ActuatorRow& a,
              const ActuatorRow& b, double lowT, const Followed& before, double highT,
              const Followed& after, const Same& same, Followed& at) {
  Followed low = before;
  at = after;
  while (highT - lowT > crossingTimeTolerance(highT, b.t - a.t)) {
    const double middle = 0.5 * (lowT + highT);
    const PoseVector actuators = actuatorsAlong(a, b, middle);
    const Nearest n = nearestMode(m, c, actuators, low.pose, middle);
    if (!n.coordinates) break;
    const Followed f = followedAt(m, c, *n.coordinates, actuators, low.workingMode);
    if (same(before, f)) {
      lowT = middle;
      low = f;
    } else {
      highT = middle;
      at = f;
    }
  }
  return 0.5 * (lowT + highT);
}

bool sameSign(double a, double b) {
  return !(std::isfinite(a) && std::isfinite(b)) || (a >= 0) == (b >= 0);
}

/// The assembly modes of `actuators`, those in `workingMode` when it is not empty.
std::vector<Followed> modesOf(const Mechanism& m, const Parametrisation& c,
                              const PoseVector& actuators, const std::string& workingMode) {
  std::vector<Followed> modes;
  std::vector<PoseVector> poses;
  try {
    poses = m.assemblyModes(c, actuators);
  } catch (const std::runtime_error& e) {  // a continuum of poses: say where
    throw std::runtime_error("at the first row: " + std::string(e.what()));
  }
  const std::unique_ptr<Mechanism> asked =
      workingMode.empty() ? nullptr : m.inWorkingMode(workingMode);
  for (const PoseVector& q : poses) {
    Followed f = followedAt(m, c, q, actuators);
    if (!asked) {
      modes.push_back(std::move(f));
    } else if (hasActuators(*asked, f.pose, actuators, 1e-6)) {
      // The mode asked, where another has these actuators too (on a boundary, a leg free).
      f.workingMode = workingMode;
      f.detDOmega = asked->kinematics(f.pose).detDOmega;
      modes.push_back(std::move(f));
    }
  }
  return modes;
}

}  // namespace

int assemblyModeCount(const Mechanism& m, const Parametrisation& c, const PoseVector& actuators,
                      const std::string& workingMode) {
  return static_cast<int>(modesOf(m, c, actuators, workingMode).size());
}

ActuatorPathReport followAssemblyMode(const Mechanism& m, const Parametrisation& c,
                                      const std::vector<ActuatorRow>& rows, int mode,
                                      const std::string& workingMode) {
  if (!m.capabilities().forwardKinematics)
    throw std::logic_error("a path of actuators needs forward kinematics");
  if (rows.size() < 2) throw std::invalid_argument("a path needs two rows at least");
  ActuatorPathReport report;
  const std::vector<Followed> start = modesOf(m, c, rows.front().actuators, workingMode);
  report.modesAtStart = static_cast<int>(start.size());
  if (mode < 0 || mode >= report.modesAtStart)
    throw std::out_of_range("mode " + std::to_string(mode + 1) + " of " +
                            std::to_string(report.modesAtStart));
  Followed current = start[static_cast<std::size_t>(mode)];
  const auto keepRow = [&] {
    report.coordinates.push_back(current.coordinates);
    report.workingModes.push_back(current.workingMode);
  };
  keepRow();
  // Events within a millionth (relative) of one another are one.
  const auto isNew = [&](double t) {
    return report.events.empty() || t - report.events.back().t > 1e-6 * (1 + std::abs(t));
  };
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    const ActuatorRow& a = rows[k];
    const ActuatorRow& b = rows[k + 1];
    double t = a.t, target = b.t;
    while (t < b.t) {
      const PoseVector actuators = actuatorsAlong(a, b, target);
      const Nearest n = nearestMode(m, c, actuators, current.pose, target);
      const bool clear = n.coordinates && n.distance < 0.5 * n.second && n.distance <= 0.25;
      if (!clear && target - t > crossingTimeTolerance(target, b.t - a.t)) {
        target = 0.5 * (t + target);
        continue;
      }
      if (!clear && !(n.coordinates && n.distance <= 0.25)) {  // gone: met another at a fold
        // The steps that found it ambiguous just before were the meeting itself.
        while (!report.events.empty() && t - report.events.back().t <= 1e-6 * (1 + std::abs(t)))
          report.events.pop_back();
        report.events.push_back({AssemblyModeEvent::Kind::Lost, t, current.coordinates, 0, ""});
        return report;
      }
      const Followed next = followedAt(m, c, *n.coordinates, actuators, current.workingMode);
      std::vector<AssemblyModeEvent> found;
      const bool changesWorkingMode = !current.workingMode.empty() && !next.workingMode.empty() &&
                                      current.workingMode != next.workingMode;
      if (!clear && !changesWorkingMode) {  // ambiguous to 1e-9 in t, and it goes on: type II
        found.push_back({AssemblyModeEvent::Kind::TypeII, target, next.coordinates, 0, ""});
      } else if (clear && !sameSign(current.detDOmega, next.detDOmega)) {
        Followed at;
        const double when = bisect(
            m, c, a, b, t, current, target, next,
            [](const Followed& x, const Followed& y) { return sameSign(x.detDOmega, y.detDOmega); },
            at);
        found.push_back({AssemblyModeEvent::Kind::TypeII, when, at.coordinates, 0, ""});
      }
      // Type I, where two modes meet at a type I pose too: each change of the working mode within
      // the step, one leg at a time (two legs in one step are two events, bisected in turn; legs
      // that change at one instant, to 1e-9 in t, are events at that instant).
      Followed from = current;
      double fromT = t;
      for (std::size_t turns = 0; changesWorkingMode && from.workingMode != next.workingMode &&
                                  turns < 2 * next.workingMode.size();
           ++turns) {
        Followed at;
        const double when = bisect(
            m, c, a, b, fromT, from, target, next,
            [](const Followed& x, const Followed& y) { return x.workingMode == y.workingMode; },
            at);
        for (std::size_t leg = 0; leg < from.workingMode.size(); ++leg)
          if (from.workingMode[leg] != at.workingMode[leg]) {
            std::string after = from.workingMode;
            after[leg] = at.workingMode[leg];
            found.push_back({AssemblyModeEvent::Kind::TypeI, when, at.coordinates,
                             static_cast<int>(leg) + 1, after});
            from.workingMode = after;
          }
        from = at;
        fromT = when;
      }
      std::sort(found.begin(), found.end(),
                [](const AssemblyModeEvent& x, const AssemblyModeEvent& y) { return x.t < y.t; });
      for (AssemblyModeEvent& e : found)
        if (e.kind == AssemblyModeEvent::Kind::TypeI || isNew(e.t))
          report.events.push_back(std::move(e));
      current = next;
      t = target;
      target = b.t;
    }
    keepRow();
  }
  return report;
}

PathClearance leastClearanceAlong(const Mechanism& m, const Parametrisation& c,
                                  const std::vector<ActuatorRow>& rows,
                                  const ActuatorPathReport& report, long workLimit) {
  PathClearance r;
  if (!report.events.empty()) {
    r.t = report.events.front().t;
    return r;
  }
  r.least = std::numeric_limits<double>::infinity();
  double last = 0, turned = 0;
  Pose previous;
  for (std::size_t k = 0; k < report.coordinates.size(); ++k) {
    const Pose pose = m.poseOf(c, report.coordinates[k]).pose;
    if (k > 0) turned += poseDistance(m, previous, pose);
    previous = pose;
    if (k > 0 && last - turned >= r.least) continue;
    const std::string& mode = report.workingModes[k];
    const std::unique_ptr<Mechanism> inMode = mode.empty() ? nullptr : m.inWorkingMode(mode);
    const PoseClearance clearance = poseClearance(inMode ? *inMode : m, c, report.coordinates[k],
                                                  ClearanceWithin::Orientation, 1e-9, workLimit);
    // No singular orientation at all: as far as a turn can be (π).
    last = clearance.outcome == PoseClearance::Outcome::NoneExists ? std::numbers::pi
           : clearance.settled && clearance.outcome == PoseClearance::Outcome::Found
               ? clearance.distance
               : clearance.lowerBound;
    turned = 0;
    r.settled = r.settled && clearance.settled;
    if (last < r.least) {
      r.least = last;
      r.t = rows[k].t;
    }
  }
  return r;
}

}  // namespace loci
