/// @file path.cpp
#include "kinematics/path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "kinematics/clearance.hpp"
#include "kinematics/forward_position.hpp"
#include "kinematics/jacobians.hpp"
#include "kinematics/singularity.hpp"

namespace loci {
namespace {

/// Clearances along the path are bounded to this (radians): no stretch below the margin by more
/// than half of it is missed, and the least clearance is found to it by branch and bound, then
/// polished by golden-section search about the best sample. (Finer would cost a sample per
/// resolution step wherever a path runs at a constant clearance.)
constexpr double kClearanceResolution = 1e-4;

/// One linear piece of a path of coordinates, in radians.
struct Stretch {
  double t0, t1;
  Vec3 q0, qDot;
  Parametrisation::TurnBounds bounds;
  Vec3 at(double t) const { return q0 + (t - t0) * qDot; }
};

Stretch stretchBetween(const Parametrisation& p, const PathRow& a, const PathRow& b) {
  Stretch s{a.t, b.t, radians(a.values), radians(b.values - a.values) / (b.t - a.t), {}};
  s.bounds = p.turnBounds(s.qDot, std::max(radians(a.values).norm(), radians(b.values).norm()));
  return s;
}

/// det D_ω and its derivative in t along a stretch.
struct Value {
  double f, df;
};

Value valueAt(const Manipulator& m, const Parametrisation& p, const Stretch& s, double t) {
  const DetDOmegaAndGradient d = detDOmegaAndGradient(m, p.orientation(s.at(t)));
  return {d.value, d.gradient.dot(s.qDot)};
}

bool positive(double f) {
  return f >= 0;
}

/// Appends the crossings within one stretch, in order of t (file comment of path.hpp).
void findCrossings(const Manipulator& m, const Parametrisation& p, const Stretch& s,
                   std::vector<PathCrossing>& out) {
  const double h = detDOmegaBound(m);
  const double slope = 3 * h * s.bounds.rate;  // ≥ |d det D_ω / dt|
  const double bend = h * (3 * s.bounds.acceleration + 9 * s.bounds.rate * s.bounds.rate);
  struct Piece {
    double a, b;
    Value va, vb;
  };
  const auto tolerance = [&](double t) { return crossingTimeTolerance(t, s.t1 - s.t0); };
  // det D_ω at rounding's level: the path runs in the singular surface (or the design is
  // singular everywhere); a piece with both ends there is one touch, not halved further.
  const double singular = 1e-12 * h;
  std::vector<Piece> pending{{s.t0, s.t1, valueAt(m, p, s, s.t0), valueAt(m, p, s, s.t1)}};
  while (!pending.empty()) {
    const Piece piece = pending.back();
    pending.pop_back();
    const double width = piece.b - piece.a;
    if (std::abs(piece.va.f) + std::abs(piece.vb.f) > slope * width) continue;  // no zero
    const bool change = positive(piece.va.f) != positive(piece.vb.f);
    const bool monotone = std::max(std::abs(piece.va.df), std::abs(piece.vb.df)) > bend * width;
    if (monotone && !change) continue;
    if (monotone) {  // exactly one zero: bisect it
      double a = piece.a, b = piece.b;
      const bool atA = positive(piece.va.f);
      while (b - a > tolerance(b)) {
        const double middle = 0.5 * (a + b);
        if (middle <= a || middle >= b) break;
        (positive(valueAt(m, p, s, middle).f) == atA ? a : b) = middle;
      }
      const double t = 0.5 * (a + b);
      out.push_back({t, degrees(s.at(t)), false});
      continue;
    }
    const double middle = 0.5 * (piece.a + piece.b);
    const bool alongTheSurface =
        std::abs(piece.va.f) <= singular && std::abs(piece.vb.f) <= singular;
    if (alongTheSurface || width <= tolerance(piece.b) || middle <= piece.a || middle >= piece.b) {
      out.push_back({middle, degrees(s.at(middle)), !change});
      continue;
    }
    const Value vm = valueAt(m, p, s, middle);
    pending.push_back({middle, piece.b, vm, piece.vb});
    pending.push_back({piece.a, middle, piece.va, vm});
  }
}

/// The path parametrised by a bound on the angle it turns: s(t) = ∫ rate dt, so that the
/// rotations at s1 and s2 are at most |s2 − s1| apart, and the clearance changes by no more.
class TurnedLength {
 public:
  TurnedLength(const Manipulator& m, const Parametrisation& p, const std::vector<PathRow>& rows)
      : m_(m), p_(p) {
    length_.push_back(0);
    for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
      stretches_.push_back(stretchBetween(p, rows[k], rows[k + 1]));
      const Stretch& s = stretches_.back();
      length_.push_back(length_.back() + s.bounds.rate * (s.t1 - s.t0));
    }
  }

  const std::vector<Stretch>& stretches() const { return stretches_; }
  double total() const { return length_.back(); }

  struct Sample {
    double s, t, clearance;
    Vec3 anglesDeg;
  };

  Sample sampleAt(double s) {
    const std::size_t k = std::min<std::size_t>(
        stretches_.size() - 1,
        std::upper_bound(length_.begin(), length_.end(), s) - length_.begin() - 1);
    const Stretch& stretch = stretches_[k];
    const double turned = length_[k + 1] - length_[k];
    const double t = turned > 0 ? stretch.t0 + (s - length_[k]) / turned * (stretch.t1 - stretch.t0)
                                : stretch.t0;
    const Vec3 q = stretch.at(std::clamp(t, stretch.t0, stretch.t1));
    ++computed;
    return {s, t, singularityClearance(m_, p_.orientation(q).rotation).angle, degrees(q)};
  }

  long computed = 0;

 private:
  const Manipulator& m_;
  const Parametrisation& p_;
  std::vector<Stretch> stretches_;
  std::vector<double> length_;  ///< s at each row
};

using Sample = TurnedLength::Sample;

/// The least clearance between two samples can be no less than this (1-Lipschitz in s).
double leastBetween(const Sample& a, const Sample& b) {
  return std::max(0.0, 0.5 * (a.clearance + b.clearance - (b.s - a.s)));
}

/// Appends the samples after `a` up to and including `b`, adding between them wherever the
/// clearance might dip below `margin` unseen.
void walkGap(TurnedLength& path, const Sample& a, const Sample& b, double margin,
             std::vector<Sample>& out) {
  if (a.clearance >= margin && b.clearance >= margin && leastBetween(a, b) < margin &&
      b.s - a.s > kClearanceResolution) {
    const Sample middle = path.sampleAt(0.5 * (a.s + b.s));
    walkGap(path, a, middle, margin, out);
    walkGap(path, middle, b, margin, out);
    return;
  }
  out.push_back(b);
}

/// Lowers `best` to the least clearance between a and b, to kClearanceResolution.
void refineGap(TurnedLength& path, const Sample& a, const Sample& b, Sample& best) {
  if (leastBetween(a, b) >= best.clearance - kClearanceResolution ||
      b.s - a.s <= kClearanceResolution)
    return;
  const Sample middle = path.sampleAt(0.5 * (a.s + b.s));
  if (middle.clearance < best.clearance) best = middle;
  if (a.clearance <= b.clearance) {
    refineGap(path, a, middle, best);
    refineGap(path, middle, b, best);
  } else {
    refineGap(path, middle, b, best);
    refineGap(path, a, middle, best);
  }
}

/// The least clearance over samples[first..last] and the gaps between them: branch and bound to
/// kClearanceResolution, then golden-section search within that of the best sample.
Sample leastOver(TurnedLength& path, const std::vector<Sample>& samples, std::size_t first,
                 std::size_t last) {
  Sample best = samples[first];
  for (std::size_t k = first; k <= last; ++k)
    if (samples[k].clearance < best.clearance) best = samples[k];
  for (std::size_t k = first; k < last; ++k) refineGap(path, samples[k], samples[k + 1], best);
  const double golden = 0.5 * (std::sqrt(5.0) - 1);
  double a = std::max(samples[first].s, best.s - 2 * kClearanceResolution);
  double b = std::min(samples[last].s, best.s + 2 * kClearanceResolution);
  Sample left = path.sampleAt(b - golden * (b - a)), right = path.sampleAt(a + golden * (b - a));
  for (int step = 0; step < 40 && b - a > 1e-12; ++step) {
    if (left.clearance < right.clearance) {
      b = right.s;
      right = left;
      left = path.sampleAt(b - golden * (b - a));
    } else {
      a = left.s;
      left = right;
      right = path.sampleAt(a + golden * (b - a));
    }
  }
  for (const Sample& s : {left, right})
    if (s.clearance < best.clearance) best = s;
  return best;
}

}  // namespace

std::vector<PathCrossing> pathCrossings(const Manipulator& m, const Parametrisation& p,
                                        const std::vector<PathRow>& rows) {
  std::vector<PathCrossing> found;
  for (std::size_t k = 0; k + 1 < rows.size(); ++k)
    findCrossings(m, p, stretchBetween(p, rows[k], rows[k + 1]), found);
  return mergedCrossings(found);
}

AnglePathReport analyseAnglePath(const Manipulator& m, const Parametrisation& p,
                                 const std::vector<PathRow>& rows, double margin) {
  if (rows.size() < 2) throw std::invalid_argument("a path needs two rows at least");
  AnglePathReport report;
  TurnedLength path(m, p, rows);
  report.crossings = pathCrossings(m, p, rows);

  // Samples: step by the clearance above the margin, at least by half the margin, then filled
  // in wherever the bound between two samples dips below the margin.
  // (At least the resolution, and a step that moves s.)
  const double least = std::max(margin > 0 ? margin / 2 : radians(0.5), kClearanceResolution);
  std::vector<Sample> samples{path.sampleAt(0)};
  while (samples.back().s < path.total()) {
    const Sample a = samples.back();
    const double step =
        std::max({a.clearance - margin, least, 8 * std::numeric_limits<double>::epsilon() * a.s});
    walkGap(path, a, path.sampleAt(std::min(path.total(), a.s + step)), margin, samples);
  }

  // Stretches below the margin: a near miss each, unless it holds a crossing.
  for (std::size_t k = 0; k < samples.size(); ++k) {
    if (samples[k].clearance >= margin) continue;
    std::size_t end = k;
    while (end + 1 < samples.size() && samples[end + 1].clearance < margin) ++end;
    const std::size_t first = k > 0 ? k - 1 : k;
    const std::size_t last = std::min(end + 1, samples.size() - 1);
    const bool crosses = std::any_of(
        report.crossings.begin(), report.crossings.end(),
        [&](const PathCrossing& c) { return c.t >= samples[first].t && c.t <= samples[last].t; });
    if (!crosses) {
      const Sample nearest = leastOver(path, samples, first, last);
      report.nearMisses.push_back({nearest.t, nearest.anglesDeg, nearest.clearance});
    }
    k = end;
  }

  if (!report.crossings.empty()) {
    report.minClearance = 0;
    report.minClearanceT = report.crossings.front().t;
  } else {
    const Sample best = leastOver(path, samples, 0, samples.size() - 1);
    report.minClearance = best.clearance;
    report.minClearanceT = best.t;
    for (const PathNearMiss& n : report.nearMisses)
      if (n.clearance < report.minClearance) {
        report.minClearance = n.clearance;
        report.minClearanceT = n.t;
      }
    // A dip below the margin too shallow for the samples to show, found by the refinement: a
    // near miss too.
    if (report.minClearance < margin &&
        std::none_of(report.nearMisses.begin(), report.nearMisses.end(),
                     [&](const PathNearMiss& n) { return n.t == report.minClearanceT; })) {
      report.nearMisses.push_back({best.t, best.anglesDeg, best.clearance});
      std::sort(report.nearMisses.begin(), report.nearMisses.end(),
                [](const PathNearMiss& a, const PathNearMiss& b) { return a.t < b.t; });
    }
  }
  report.clearancesComputed = path.computed;
  return report;
}

namespace {

double angleBetween(const Mat3& a, const Mat3& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

double detAt(const Manipulator& m, const Mat3& r) {
  return jacobianDOmega(m, r).determinant();
}

/// The least clearance: 0 at the first event, else over the rows the mode reached, to
/// kClearanceResolution.
void finish(const Manipulator& m, const std::vector<PathRow>& rows, LengthPathReport& report);

}  // namespace

LengthPathReport followModeAlongPath(const Manipulator& m, const std::vector<PathRow>& rows,
                                     int mode) {
  if (rows.empty()) throw std::invalid_argument("a path needs one row at least");
  LengthPathReport report;
  const std::vector<AssemblyMode> start = forwardPosition(m, rows.front().values);
  report.modesAtStart = static_cast<int>(start.size());
  if (mode < 0 || mode >= report.modesAtStart)
    throw std::out_of_range("mode " + std::to_string(mode + 1) + " of " +
                            std::to_string(report.modesAtStart));
  Mat3 current = start[mode].rotation;
  report.rotations.push_back(current);
  for (std::size_t k = 0; k + 1 < rows.size(); ++k) {
    const PathRow& a = rows[k];
    const PathRow& b = rows[k + 1];
    double t = a.t, target = b.t;
    while (t < b.t) {
      const Vec3 lengths = a.values + (target - a.t) / (b.t - a.t) * (b.values - a.values);
      double nearest = std::numeric_limits<double>::infinity(), second = nearest;
      Mat3 found = current;
      for (const AssemblyMode& candidate : forwardPosition(m, lengths)) {
        const double d = angleBetween(current, candidate.rotation);
        if (d < nearest) {
          second = nearest;
          nearest = d;
          found = candidate.rotation;
        } else {
          second = std::min(second, d);
        }
      }
      const bool clear = nearest < 0.5 * second && nearest <= 0.25;
      if (!clear && target - t > crossingTimeTolerance(target, b.t - a.t)) {
        target = 0.5 * (t + target);
        continue;
      }
      if (!clear && !(nearest <= 0.25)) {  // gone: met another mode at a fold
        // The steps that found it ambiguous just before were the meeting itself.
        while (!report.events.empty() && t - report.events.back().t <= 1e-6 * (1 + std::abs(t)))
          report.events.pop_back();
        report.events.push_back({ModeEvent::Kind::Lost, t, current});
        finish(m, rows, report);
        return report;
      }
      const bool passes = !clear || (detAt(m, current) >= 0) != (detAt(m, found) >= 0);
      if (passes && (report.events.empty() ||
                     target - report.events.back().t > 1e-6 * (1 + std::abs(target))))
        report.events.push_back({ModeEvent::Kind::Singular, target, found});
      current = found;
      t = target;
      target = b.t;
    }
    report.rotations.push_back(current);
  }
  finish(m, rows, report);
  return report;
}

namespace {

void finish(const Manipulator& m, const std::vector<PathRow>& rows, LengthPathReport& report) {
  if (!report.events.empty()) {
    report.minClearance = 0;
    report.minClearanceT = report.events.front().t;
    return;
  }
  // A row's clearance is at least the last one computed less the turn since (triangle
  // inequality): rows that cannot be nearer than the least so far are skipped.
  double least = std::numeric_limits<double>::infinity(), last = 0, turned = 0;
  for (std::size_t k = 0; k < report.rotations.size(); ++k) {
    if (k > 0) turned += angleBetween(report.rotations[k - 1], report.rotations[k]);
    if (k > 0 && last - turned >= least - kClearanceResolution) continue;
    last = singularityClearance(m, report.rotations[k]).angle;
    turned = 0;
    if (last < least) {
      least = last;
      report.minClearance = last;
      report.minClearanceT = rows[k].t;
    }
  }
}

}  // namespace

}  // namespace loci
