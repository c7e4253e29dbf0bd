/// @file touch_zeros.hpp
/// @brief Where a sampled field reaches zero without changing sign: the singular points that a
/// zero contour cannot show. Marching squares draws f = 0 only where f changes sign between
/// samples; a determinant that touches zero and turns back (the Agile Eye's det D_ω, zero on six
/// curves of orientations that a plane meets in points) leaves a contour plot empty.
///
/// Method (docs/MATHEMATICS.md, "Zeros without a sign change"): every sample where |f| is least
/// among its eight neighbours, with no sign change among the nine, and no more than twice what |f|
/// rises from it to a neighbour (within a cell of a zero |f| is at most that rise, whether it
/// grows as the distance d from it, a cone, or as d², a double zero), starts a local search for
/// the least |f| near it (the Nelder–Mead simplex, which needs no derivative: at such a zero f
/// may be smooth, |f| ~ d², or have a cone, |f| ~ d, as the Agile Eye's has where a leg's inverse
/// kinematics is degenerate). A point where |f| falls to 1e-9 of max |f| over the plane is a
/// zero without a sign change, then placed by Newton's method on ∇f = 0 (simplex.hpp) where f is
/// smooth there (a double zero, which |f| alone places only to √1e-9 of the scale); a search that
/// stops above it found a minimum of |f| that is not a zero, and so does one that ends more than a
/// cell and a half from its sample or in a grid cell whose samples change sign (on the ordinary
/// curve of zeros that marching squares draws there; where a sample of the cell is out of reach,
/// one where f changes sign on a circle of a tenth, a hundredth or a thousandth of a cell about it;
/// for the reach, whose zeros are the drawn boundary of reach, also one where it changes sign a
/// tenth of a cell about it). A loop of zeros smaller than a cell, in a cell of one sign, is a
/// point; a zero without a sign change in a cell that a drawn curve crosses is taken as on that
/// curve. Points within a hundredth of a grid cell of each other are one. No search starts beside
/// a sample out of the working mode's reach (det C NaN), where a field may fall towards zero only
/// because it ends there.
#pragma once

#include <functional>
#include <vector>

#include "fields/field.hpp"
#include "fields/refine.hpp"
#include "fields/sampling.hpp"

namespace loci {

/// What the search did, for tests and benchmarks.
struct TouchZeroReport {
  int candidates = 0;    ///< the samples it started from
  int evaluations = 0;   ///< of the field, over every local search
  double tolerance = 0;  ///< 1e-9 of max |f|: a zero is a point where |f| is at most this
};

/// The points (u, v) of `sampled`'s plane where `field` is zero without changing sign: each with
/// |f| ≤ 1e-9 max |f|, in the plane's domain, in the order of their samples (v, then u).
std::vector<Vec2> touchZeros(const SampledPlane& sampled, Field field, const Mechanism& mechanism,
                             const Parametrisation& c, TouchZeroReport* report = nullptr);

/// What the certificate (touch_certificate.hpp) says of a plane's search.
struct TouchCertificateReport {
  bool bounded = false;          ///< the field has bounds; else nothing is certified
  bool complete = true;          ///< the certificate ended before its work limit
  long boxes = 0;                ///< boxes whose bounds were computed
  Vec2 finest = Vec2::Zero();    ///< the sides of the smallest boxes, in u and v
  int sets = 0;                  ///< sets of boxes the bounds left undecided
  int foundBySets = 0;           ///< zeros the candidates missed, found from a set
  int onDrawnCurves = 0;         ///< zeros found from a set in a cell that marching squares draws
  int besideReach = 0;           ///< sets beside the boundary of reach not accounted for
  double besideReachWithin = 0;  ///< how far from it (degrees) those sets may be, at most
  int unexplained = 0;           ///< other sets not accounted for
  Vec2 firstUnexplained = Vec2::Zero();  ///< the first one's box of least |f|, and that |f|
  double leastUnexplained = 0;
  /// Every set of undecided boxes is accounted for by a zero found, but for those beside the
  /// boundary of reach (not certified). A set is accounted for as a whole: where it runs along
  /// curves that nearly cross, one zero on them accounts for all of it.
  bool certified() const { return bounded && complete && unexplained == 0; }
};

/// Certifies touchZeros' `points` (touch_certificate.hpp). The boxes the bounds leave undecided
/// make sets of neighbours, those beside the boundary of reach apart from the others. A set is
/// accounted for by one of the points, or else by a zero a search from its box of least |f| (the
/// simplex) finds: within two boxes of its bounding box, or, beside the boundary of reach, of one
/// of its boxes, and there only a set no more than a grid cell across (a band along the boundary is
/// not accounted for by one zero). A zero in a grid cell whose samples change sign is on the
/// curve marching squares draws in it (where curves cross, their gradient zero too), one where f
/// has one sign about it is added to `points`, and an ordinary one in a cell cut by the boundary
/// of reach (drawn nowhere) accounts for nothing. A set not accounted for is beside the boundary
/// of reach (besideReach) or unexplained: not certified. `tolerance` is the search's (1e-9 max
/// |f|).
TouchCertificateReport certifyTouchZeros(const SampledPlane& sampled, Field field,
                                         const Mechanism& mechanism, const Parametrisation& c,
                                         std::vector<Vec2>& points, double tolerance);

/// The points as the sets they are: each a chain of points no more than four grid cells from the
/// next with |f| (`magnitude`) at most `tolerance` halfway between, in order along it. A chain of
/// three or more is a curve of zeros (a field that touches zero along a line of the plane:
/// det E = sin θ along a tilt-and-torsion plane's edge θ = 0); shorter ones are points.
std::vector<std::vector<Vec2>> touchChains(const std::vector<Vec2>& points, const Plane& plane,
                                           const std::function<double(const Vec2&)>& magnitude,
                                           double tolerance);

}  // namespace loci
