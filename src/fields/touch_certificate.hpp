/// @file touch_certificate.hpp
/// @brief Where a field cannot reach zero without a sign change, proved box by box over a plane
/// or a volume of pose coordinates: the certificate behind the searches of touch_zeros.hpp and
/// touch_curves.hpp.
///
/// Method (docs/MATHEMATICS.md, "Zeros without a sign change", "Certified"): over a box of
/// coordinates every point x is reached from the centre c along a line q(t) = c + t (x − c),
/// t ∈ [0, 1], on which the pose moves at a bounded speed and turn (MotionBound, from the
/// parametrisation's turnBounds). With f's value and gradient at the centre, g = Σ_k |∂f/∂q_k| h_k
/// (h_k the half-widths), and a bound K on |d²f/dt²| along every such line:
/// - |f(c)| > g + K/2: f has no zero in the box;
/// - g > 2 K: f's gradient along the plane is nowhere zero in the box (with e and x − c in the
///   box's half-widths, |eᵀ H a| ≤ 2 K by polarisation), so every zero there is one where f
///   changes sign, which marching squares draws: none touches zero without changing sign;
/// - |f(c)| > K/2: no point x of the box has f(x) = 0 and ∇f(x) = 0 both (along the line from c
///   to x, φ(t) = f(c + t(x − c)), φ(0) = φ(1) − φ'(1) + ∫₀¹ s φ''(s) ds, so |f(c)| ≤ K/2 there),
///   so again every zero in the box changes sign.
/// A box none of the tests decides is split in four (eight in a volume), down to `finest` of the
/// ranges; those left are where a zero without a sign change may be, and the search must
/// account for each.
/// The bounds: det D_ω's from the rows of Mechanism::typeIIMatrix (typeIIMotionTest, which also
/// proves Q invertible over the box outright), det E's from the parametrisation's closed form,
/// the reach's from each leg's margin (Mechanism::reachRateBound); a box that one leg's margin
/// proves out of the working mode's reach has no value of any field there. Where det D_ω is a
/// series of the grid's coordinates (a polynomial of the positions and a trigonometric one of
/// the angles whose R is a product of turns about axes: the paper's family's rows are linear in
/// R, the hexapod's and the 3-RPR's affine in R and in the position), it is fitted once, and its
/// derivatives at a box's centre and a bound on its third derivatives over the box give f, g and
/// a K near the least: those bounds are used first. Where det D_ω is a series through the legs'
/// square roots (Mechanism::RadicalForm, the general 3-RRR's: det D_ω · N = Σ_S Π C_ii T_S), the
/// T_S and the legs' margins Δ_i are such series, F is bounded through them (box_jet.hpp), and
/// beside the boundary of reach by C_ii's range and F's monotony along Δ_i's rise; the reach of
/// such a family, min_i Δ_i, by the Δ_i's series.
#pragma once

#include <optional>
#include <vector>

#include "fields/field.hpp"
#include "fields/plane.hpp"
#include "fields/simplex.hpp"
#include "fields/volume.hpp"

namespace loci {

/// A box of a mechanism's pose coordinates (mm, degrees): centre and half-widths (0 where a
/// coordinate is fixed).
struct CoordinateBox {
  PoseVector centre;
  PoseVector half;
};

enum class BoxVerdict {
  NoZero,   ///< f ≠ 0 throughout the box, or the box is out of reach throughout
  NoTouch,  ///< f's gradient along the box's coordinates is nowhere zero: any zero changes sign
  NoTouchingZero,  ///< f and its gradient are nowhere both zero: any zero changes sign
  Undecided,       ///< no test decides
};

/// Whether loci bounds `field` of `mechanism` over every box (boxVerdict): det D_ω (normalised or
/// not) of a family whose pose is an orientation (the paper's, the 3-RRR), det E, and the reach of
/// a family with working modes. Not det D_ω where the pose has a position (its series serves
/// there: certifyPlane), nor a prismatic family's det C.
bool hasBoxBounds(Field field, const Mechanism& mechanism);

/// What the bounds say of `field` over `box` (needs hasBoxBounds). `nearReach`, when given, is
/// set where the box may straddle the boundary of the working mode's reach (a leg's margin is
/// not of one sign over it), or where its turns reach that boundary, so that D_ω's rates have
/// no bound (the 3-RRR's C_ii → 0 there), or where an undecided box is within 16 times its
/// turns (MotionBound::spread: about its side) of it, where the bounds grow as 1/|C_ii|.
BoxVerdict boxVerdict(Field field, const Mechanism& mechanism, const Parametrisation& c,
                      const CoordinateBox& box, bool* nearReach = nullptr);

/// A box of a plane's (u, v) (D = 2; the grid's code is written for any D).
template <int D>
struct CertificateBox {
  Eigen::Matrix<double, D, 1> centre;
  Eigen::Matrix<double, D, 1> half;
  bool nearReach = false;  ///< beside the boundary of reach (boxVerdict)
};
using PlaneBox = CertificateBox<2>;

template <int D>
struct Certificate {
  bool bounded = false;  ///< the field has bounds; else nothing is certified
  long boxes = 0;        ///< boxes whose bounds were computed
  Eigen::Matrix<double, D, 1> finest = Eigen::Matrix<double, D, 1>::Zero();  ///< their half-widths
  /// The boxes neither test decided at the finest size, in the order of the grid's blocks.
  std::vector<CertificateBox<D>> undecided;
  /// False where the work limit stopped it before every box was decided or left undecided at
  /// the finest size: then nothing is certified.
  bool complete = true;
};
using PlaneCertificate = Certificate<2>;

/// Boxes a certificate computes at most (a few seconds).
inline constexpr long kCertificateWorkLimit = 1'000'000;

/// Certifies `plane` for `field` (bounded where det D_ω is a series of the plane's coordinates, or
/// one through the legs' square roots, or the reach by its legs' margins' series; else where
/// hasBoxBounds): blocks of up to 8 × 8 grid cells, each split in four where its
/// bounds decide nothing, down to boxes `finestFraction` of the plane's ranges across. Boxes
/// wholly outside the plane's domain (a rotation vector's disc) are not examined.
PlaneCertificate certifyPlane(const Plane& plane, Field field, const Mechanism& mechanism,
                              const Parametrisation& c, double finestFraction = 1e-4,
                              long workLimit = kCertificateWorkLimit);

/// Whether the certificates' series can take `c`'s coordinates of `mechanism`'s poses: its angles
/// turn R by whole multiples of them (a product of turns about axes, Parametrisation::axisFactors;
/// not the rotation vector), or the pose turns about one axis.
bool seriesCoordinates(const Mechanism& mechanism, const Parametrisation& c);

/// What `plane`'s series bounds say of each of `boxes` (boxes of the plane's (u, v)): det Q's
/// series, or det D_ω's and the reach's by the legs' square roots (Mechanism::RadicalForm), as
/// certifyPlane uses them first; nothing where the plane has neither.
std::optional<std::vector<BoxVerdict>> seriesVerdicts(const Plane& plane, Field field,
                                                      const Mechanism& mechanism,
                                                      const Parametrisation& c,
                                                      const std::vector<PlaneBox>& boxes);

using VolumeBox = CertificateBox<3>;
using VolumeCertificate = Certificate<3>;

/// Certifies `volume` for `field` as certifyPlane does a plane: blocks of up to 8 × 8 × 8 grid
/// cells, each split in eight where its bounds decide nothing, down to `finestFraction` of the
/// volume's ranges. Boxes wholly outside the ball, when there is one, are not examined. Bounded
/// only where det Q is a series of the volume's coordinates (the paper's family but over the
/// rotation vector, the hexapod's, the 3-RPR's, a 3-RRR's whose legs' arcs are all 90°, the
/// Agile Eye's), and for the reach where the legs' margins Δ_i are (every 3-RRR's but over the
/// rotation vector); not det D_ω by the legs' square roots (spherical-3rrr-volume: 3.8 million
/// boxes and 44 s at 3e-3 of its ranges), nor by the motion: the bounds from the pose's motion need
/// boxes so small along the boundary of reach and the surfaces of det D_ω = 0 that the work limit
/// stops them in a volume (1,000,000 boxes, 0.3–3 s, for the scenes' 3-RRR and rotation-vector
/// volumes, at 1e-4 of the ranges).
VolumeCertificate certifyVolume(const Volume& volume, Field field, const Mechanism& mechanism,
                                const Parametrisation& c, double finestFraction,
                                long workLimit = kCertificateWorkLimit);

/// The undecided boxes in sets of neighbours (boxes that touch, corners too), each set as
/// indices into `certificate.undecided`.
std::vector<std::vector<int>> undecidedClusters(const PlaneCertificate& certificate,
                                                const Plane& plane);
std::vector<std::vector<int>> undecidedClusters(const VolumeCertificate& certificate,
                                                const Volume& volume);

}  // namespace loci
