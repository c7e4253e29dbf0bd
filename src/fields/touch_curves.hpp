/// @file touch_curves.hpp
/// @brief Where a field sampled over a volume reaches zero without changing sign: the curves (and
/// lone points) that no level surface shows. A determinant that touches zero and turns back (the
/// Agile Eye's det D_ω, zero on six curves of orientations) has no surface det = 0 for marching
/// cubes to find, however fine the grid.
///
/// Method (docs/MATHEMATICS.md, "Zeros without a sign change"): a curve of such zeros meets the
/// grid's planes across it in points where the field, restricted to the plane, touches zero
/// without a sign change; the plane search (touch_zeros.hpp) finds them in every plane of the
/// grid across each of the three axes, so that a curve lying along the planes of one axis is met
/// by those of another. Each point not yet on a curve starts a trace both ways: a step along the
/// curve's direction, then the least |f| in the plane across it through that point (the same
/// Nelder–Mead search), accepted when |f| there is at most 1e-9 of max |f| and the chord to it
/// leaves the curve by at most `chordTolerance` (the least |f| across the chord's midpoint is
/// that far from the midpoint); the step halves where either fails and grows where the curve is
/// straight. Each vertex is placed by Newton's method on ∇f = 0 in the plane across the curve
/// (simplex.hpp), where the zero is double. A trace ends on the domain's boundary (its last point
/// found on the box's face or the ball's sphere), where it closes on its start, or where no zero
/// continues it (out of reach, or a point alone).
#pragma once

#include <vector>

#include "fields/field.hpp"
#include "fields/sampling.hpp"

namespace loci {

/// What the search found: curves (each in order along it, its first point repeated at the end
/// when it is closed) and points alone, in the volume's coordinates (q1, q2, q3).
struct TouchCurves {
  std::vector<std::vector<Vec3>> curves;
  std::vector<Vec3> points;
};

/// What the search did, for tests, benchmarks and what a panel says.
struct TouchCurveReport {
  int seeds = 0;  ///< points found in the grid's planes
  int surfaceSeeds =
      0;  ///< of them, on a surface of zeros (a line of them in a plane; a trace met one)
  int evaluations = 0;        ///< of the field, in the traces (the planes' searches not counted)
  double tolerance = 0;       ///< 1e-9 of max |f| over the volume
  double chordTolerance = 0;  ///< as asked, in the coordinates' units along each axis
};

/// What the certificate over a volume proved of touchCurves' curves and points
/// (touch_certificate.hpp), as TouchCertificateReport says it of a plane's points.
struct TouchCurveCertificate {
  bool bounded = false;        ///< the field has bounds there; else nothing is certified
  bool complete = true;        ///< the certificate ended before its work limit
  long boxes = 0;              ///< boxes whose bounds were computed
  Vec3 finest = Vec3::Zero();  ///< the sides of the smallest boxes, along q1, q2, q3
  int sets = 0;                ///< sets of boxes the bounds left undecided
  int foundBySets = 0;         ///< zeros the curves missed, found from a set (added as points)
  int onDrawnSurfaces = 0;     ///< zeros found from the sets where f changes sign about them
  int unexplained = 0;         ///< sets not accounted for
  Vec3 firstUnexplained = Vec3::Zero();  ///< a box of the first of them left unaccounted for
  /// Every set is accounted for by the curves and points found, or by zeros found from it.
  bool certified() const { return bounded && complete && unexplained == 0; }
};

/// Certifies `found` over `sampled`'s volume (certifyVolume, to 1e-3 of its ranges: only where
/// det Q, or for the reach the legs' margins Δ_i, is a series of the volume's coordinates). The
/// boxes the bounds leave undecided make sets of neighbours. A set's boxes within 40 boxes (of the
/// finest sides) of a curve or point of `found` are accounted for, where one passes within two
/// boxes of the set's bounding box; others, by zeros that a search from the box of least |f| of
/// those left (the simplex over the volume) finds within two boxes of the set: one where f changes
/// sign a tenth of a cell about it (a surface marching cubes draws) accounts for the boxes within
/// 10 boxes of it, and up to 64 may share a set (once a search finds none, or one that accounts for
/// no box, the next start from a box's size rather than the set's); one where f touches zero is one
/// the traces missed, added to `found` as a point alone, and accounts for a set only alone (a set
/// that runs on beyond 40 boxes of it is a curve not found). A set with boxes left is not
/// certified.
TouchCurveCertificate certifyTouchCurves(const SampledVolume& sampled, Field field,
                                         const Mechanism& mechanism, const Parametrisation& c,
                                         TouchCurves& found);

/// The curves of `sampled`'s volume where `field` is zero without changing sign, every vertex
/// with |f| ≤ 1e-9 max |f|. `chordTolerance` is in grid cells (1e-5: 4e-5° on a 4° grid): how far
/// a straight piece between two vertices may stray from the curve. `sampled` must hold `field`,
/// and det C where the mechanism has working modes (no search starts beside a sample out of
/// reach).
TouchCurves touchCurves(const SampledVolume& sampled, Field field, const Mechanism& mechanism,
                        const Parametrisation& c, double chordTolerance = 1e-5,
                        TouchCurveReport* report = nullptr);

}  // namespace loci
