/// @file mechanism.hpp
/// @brief A parallel mechanism: a family (its pose coordinates, actuators, inverse kinematics
/// and Jacobians, in one convention for all) and a design (its geometry), behind one
/// interface; the families are rows of one table (mechanism_families.cpp), one file each under
/// kinematics/families/.
///
/// The convention (docs/MATHEMATICS.md, "Mechanisms"): C q̇ = D_ω t, q the actuators' values
/// and t the platform's twist (ṗ, ω) in the base frame (for a planar mechanism (ẋ, ẏ, ω_z));
/// D = D_ω E for the rates of the pose coordinates, t = E ċ. Type I singularities where
/// det C = 0 (an actuator loses a freedom), type II where det D_ω = 0 (the platform gains one).
/// For a prismatic leg from base point a_i to platform point b_i, differentiating
/// L_i² = |s_i|², s_i = p + R b_i − a_i, gives C = diag(2 L_i) and row i of D_ω
/// 2 [s_iᵀ, (c_i × s_i)ᵀ] with c_i = R b_i: 2 L_i times the leg's line in Plücker coordinates
/// (its moment about p).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/parametrisation.hpp"
#include "kinematics/singularity.hpp"
#include "kinematics/types.hpp"

namespace loci {

/// A pose's coordinates, actuators' values, or a twist: at most kMaxDof numbers, on the stack.
using PoseVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxDof, 1>;
/// A Jacobian: at most kMaxDof × kMaxDof, on the stack.
using SquareMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxDof, kMaxDof>;

enum class Unit { Millimetre, Degree };

/// One coordinate of a mechanism's pose, or one actuator: its name in files and on the command
/// line, its label in figures (markup), and its unit.
struct Quantity {
  std::string name;   ///< "x", "theta1", "phi", "L1"
  std::string label;  ///< "x", "θ_{1}", "φ", "L_{1}"
  Unit unit;
};

/// Where the platform is: its position p (mm) and orientation R in the base frame. A planar
/// mechanism's pose has z = 0 and R a rotation about z.
struct Pose {
  Vec3 position = Vec3::Zero();
  Mat3 rotation = Mat3::Identity();
};

/// A pose from its coordinates, and the map from their rates to the twist.
struct PoseAndRates {
  Pose pose;
  SquareMatrix e;  ///< t = E ċ, ċ in mm and radians per unit time
};

/// The kinematics of a design at one pose.
struct PoseKinematics {
  PoseVector actuators;  ///< the actuators' values: leg lengths L_i (mm), joint angles (degrees)
  SquareMatrix c;        ///< C: diag(2 L_i) for prismatic legs
  SquareMatrix dOmega;   ///< D_ω, C q̇ = D_ω t
  double detC = 0;
  double detDOmega = 0;
  /// False where the working mode cannot reach the pose (a leg's equation has no real
  /// solution): outside its workspace, C, D_ω, their determinants and the actuators of the legs
  /// that cannot reach are then NaN (figures leave it blank).
  bool reachable = true;
};

/// A working mode's reach (PoseBatchOutputs::reach) computed a little below 0 at a pose on the
/// boundary of its workspace, down to this, is on the boundary: a leg's terms are at most 4, and
/// forward kinematics and a figure's type I loci refine to 1e-12 of that. Its surfaces and
/// curves are drawn at this level, so that a reach that only touches 0 (the Agile Eye's) draws
/// none from rounding.
inline constexpr double kReachRounding = 1e-10;

/// Where a batch of poses' quantities go (Mechanism::evaluateRow): one value a pose in each
/// array that is not null.
struct PoseBatchOutputs {
  double* detDOmega = nullptr;
  double* normalisedDetDOmega = nullptr;
  double* detC = nullptr;
  double* detE = nullptr;
  std::array<double*, kMaxDof> actuators{};  ///< actuator i's value (L_i in mm, θ_i in degrees)
  /// A family with working modes: how far the pose is inside their reach, ≥ 0 where every leg
  /// reaches it and < 0 where one cannot, zero on the boundary (Mechanism::reachMeaning).
  double* reach = nullptr;
};
// Where a pose is out of reach (PoseKinematics::reachable), every output of it is NaN.

/// What a family offers beyond the kinematics of a pose.
struct Capabilities {
  bool forwardKinematics = false;  ///< every assembly mode for given actuators
  bool clearance = false;          ///< the certified distance to the nearest singular pose
  bool paths = false;              ///< paths checked against the loci
};

/// A motion of the platform, bounded (Mechanism::dOmegaRowBounds): its position on the
/// segment from `from` to `to` (mm), or anywhere within half its length of its middle (every
/// family's bounds hold over that ball), at a constant velocity of at most `speed` (mm per unit
/// time),
/// its orientation any, turning at most at `turnRate` (radians per unit time) with an angular
/// acceleration of at most `turnAcceleration`, and within the geodesic angle `spread` (radians)
/// of the orientation `around` (π, the default: any orientation). A family whose bounds hold for
/// every orientation ignores `around` and `spread`; one whose D_ω's rates grow without bound
/// towards the boundary of a working mode's reach (the spherical 3-RRR) needs them.
struct MotionBound {
  Vec3 from = Vec3::Zero();
  Vec3 to = Vec3::Zero();
  double speed = 0;
  double turnRate = 0;
  double turnAcceleration = 0;
  Mat3 around = Mat3::Identity();
  double spread = std::numbers::pi;
};

/// Bounds on |det D_ω|, |d det D_ω/dt| and |d² det D_ω/dt²| over a MotionBound.
struct RateBound {
  double value = 0;
  double first = 0;
  double second = 0;
};

/// Bounds on the rows r_i of D_ω P, for a fixed matrix P, over a MotionBound: |r_i| ≤ size[i],
/// |dr_i/dt| ≤ rate[i], |d²r_i/dt²| ≤ acceleration[i].
struct RowBounds {
  PoseVector size, rate, acceleration;
};

/// The nearest pose on the boundary of a working mode's reach (Mechanism::nearestReachBoundary).
struct ReachBoundary {
  double angle = 0;                  ///< geodesic, radians, from the pose's orientation
  Mat3 rotation = Mat3::Identity();  ///< the orientation there
  int leg = 0;                       ///< whose reach ends there (0-based)
};

/// A leg's margin of reach and its rate (Mechanism::reachRate).
struct ReachRate {
  double value = 0, rate = 0;
};

struct DesignInput;

/// A design's kinematics. Implementations are immutable values: every method is const and
/// safe to call from several threads at once.
class Mechanism {
 public:
  virtual ~Mechanism() = default;

  /// The family's name in manipulator files: "spherical-3ups", "planar-3rpr", "gough-stewart".
  virtual std::string_view family() const = 0;
  /// Degrees of freedom: the pose coordinates, the actuators and the twist each have as many.
  virtual int dof() const = 0;
  /// The pose coordinates in order (mm, degrees); the orientation part as `parametrisation`
  /// names it (a planar mechanism's is its own φ).
  virtual std::vector<Quantity> coordinates(const Parametrisation& parametrisation) const = 0;
  virtual std::vector<Quantity> actuators() const = 0;
  virtual Capabilities capabilities() const = 0;

  /// The pose of coordinates `coordinates` (mm and degrees, in the order of coordinates()).
  virtual PoseAndRates poseOf(const Parametrisation& parametrisation,
                              const PoseVector& coordinates) const = 0;
  /// Inverse kinematics, C and D_ω, and their determinants.
  virtual PoseKinematics kinematics(const Pose& pose) const = 0;
  /// det D_ω over a bound of |det D_ω|, in [−1, 1] and the same in any unit of length: 0 at a
  /// type II singularity. How each family bounds it is in docs/MATHEMATICS.md.
  virtual double normalisedDetDOmega(const Pose& pose) const = 0;
  /// The length (mm) that makes positions and turns commensurate (normalisedDetDOmega, the
  /// condition number, the type I test); and how many of the twist's components are the
  /// position's (0 for the paper's family, whose pose is an orientation).
  virtual double characteristicLength() const = 0;
  virtual int positionColumns() const = 0;
  /// Type I where an actuator's value is at most `tolerance.length` of the characteristic
  /// length (a leg of zero length), type II where |normalisedDetDOmega| is at most
  /// `tolerance.determinant`; a family may say otherwise (the paper's: its own tests).
  virtual Singularity classify(const PoseKinematics& kinematics, double normalised,
                               const SingularityTolerance& tolerance) const;
  /// The units of det D_ω and det C ("mm⁶", "mm³" for the paper's family: powers of mm, the
  /// position columns' entries being in mm and the rotation columns' in mm²).
  virtual std::string_view detDOmegaUnit() const = 0;
  virtual std::string_view detCUnit() const = 0;
  /// The poses along one row of a grid: `first` with coordinate `axis` set to each of
  /// `values` in turn (mm or degrees), their quantities into `out` (index k for values[k]). The
  /// samplers' one call a row: a family does the loop itself, with no virtual call a pose
  /// (evaluateRowOf, below, for a final class).
  virtual void evaluateRow(const Parametrisation& parametrisation, const PoseVector& first,
                           int axis, std::span<const double> values,
                           const PoseBatchOutputs& out) const = 0;
  /// The design as its manipulator file's keys give it (the figures' provenance).
  virtual DesignInput design() const = 0;
  /// Why every pose of the design is singular, or nothing when some pose is not.
  virtual std::optional<std::string> architecturalSingularity() const = 0;
  /// Every assembly mode with these actuators' values, as pose coordinates (mm, degrees),
  /// where capabilities().forwardKinematics; for other families it throws std::logic_error.
  virtual std::vector<PoseVector> assemblyModes(const Parametrisation& parametrisation,
                                                const PoseVector& actuators) const;

  /// dD_ω/dt at `pose` as the platform moves with the twist `twist` (ṗ in mm and ω in radians
  /// per unit time, base frame). Where capabilities() offers neither clearance nor paths it
  /// throws std::logic_error.
  virtual SquareMatrix dOmegaRate(const Pose& pose, const PoseVector& twist) const;
  /// Bounds on the rows of D_ω P over `motion`, for a fixed matrix P (P = D_ω⁻¹ at a pose keeps
  /// them close near it). Throws std::logic_error as dOmegaRate.
  virtual RowBounds dOmegaRowBounds(const MotionBound& motion, const SquareMatrix& p) const;

  /// The matrix Q whose determinant the clearances and the paths look for zeros of: det Q = 0
  /// exactly where det D_ω = 0 within reach (type II). D_ω itself (the default), or D_ω with rows
  /// multiplied by nonzero factors that keep them smooth where D_ω's are not (the spherical
  /// 3-RRR's legs with both arcs 90°, whose rows times C_ii are u_i − (u_i · v_i) v_i); its rate
  /// and its rows' bounds as dOmegaRate's and dOmegaRowBounds'.
  virtual SquareMatrix typeIIMatrix(const Pose& pose) const { return kinematics(pose).dOmega; }
  virtual SquareMatrix typeIIMatrixRate(const Pose& pose, const PoseVector& twist) const {
    return dOmegaRate(pose, twist);
  }
  virtual RowBounds typeIIRowBounds(const MotionBound& motion, const SquareMatrix& p) const {
    return dOmegaRowBounds(motion, p);
  }
  /// At a fixed orientation det D_ω is a polynomial of this degree in the position's
  /// coordinates (mm), which the clearance within the positions relies on; 0 for a family whose
  /// pose has no position.
  virtual int positionDegree() const { return 0; }
  /// At a fixed position det Q (typeIIMatrix: D_ω, or its rows times nonzero factors) is a
  /// polynomial of at most this degree in the entries of the rotation R (each row of D_ω affine
  /// in R: the number of rows that turn with it), which the certificates over grids of angles
  /// rely on; 0 where it is no polynomial (the 3-RRR's rows hold its legs' inverse kinematics,
  /// but where every leg's arcs are 90°).
  virtual int rotationDegree() const { return 0; }
  /// Where det Q is no polynomial of R but its legs' square roots make it one (the spherical
  /// 3-RRR's): det D_ω · N = Σ_S (Π_{i∈S} C_ii) T_S over the subsets S of the legs, with
  /// C_ii = ±√Δ_i (reachRate's Δ_i, the sign the working mode's), N > 0 wherever every Δ_i > 0,
  /// and Δ_i and T_S polynomials of R's entries of degrees `radicandDegree` and `termDegree`.
  /// `legs` = 0 for a family with no such form.
  struct RadicalForm {
    int legs = 0;
    int radicandDegree = 0, termDegree = 0;
  };
  virtual RadicalForm typeIIRadicalForm() const { return {}; }
  /// RadicalForm's Δ_i (`legs` of them, in `radicands`) and T_S (2^legs, S's bit i for leg i, in
  /// `terms`) at `pose`; every pose has them, in reach or not. Throws std::logic_error in a
  /// family with no such form.
  virtual void typeIIRadicals(const Pose& pose, std::span<double> radicands,
                              std::span<double> terms) const;

  /// For a family with working modes: the nearest orientation, at `pose`'s position, on the
  /// boundary of the working mode's reach (type I: a leg stretched out or folded), which the
  /// clearance and the paths stop at; nothing for a family whose legs reach every pose, or where
  /// `pose` is out of reach.
  virtual std::optional<ReachBoundary> nearestReachBoundary(const Pose&) const { return {}; }
  /// Whether det D_ω ≠ 0 wherever det C ≠ 0 within reach, proved for the design (the Agile
  /// Eye's, by Bonev, Chablat & Wenger's closed form): then its clearance is the distance to
  /// type I, nearestReachBoundary's, and no search is needed.
  virtual bool typeIIOnlyAtTypeI() const { return false; }
  /// For a family with working modes: leg i's margin of reach Δ_i (≥ 0 where it reaches the pose,
  /// 0 on the boundary) and its rate as the platform turns at ω (base frame, radians per unit
  /// time), the paths' type I test; and bounds on |dΔ_i/dt| and |d²Δ_i/dt²| for every orientation
  /// turning at most at `motion`'s rate and acceleration. Throws std::logic_error in other
  /// families.
  virtual ReachRate reachRate(int leg, const Pose& pose, const Vec3& omega) const;
  virtual RateBound reachRateBound(int leg, const MotionBound& motion) const;
  /// The rounding of reachRate's value near the boundary, where the path search takes |Δ_i| as
  /// zero.
  virtual double reachRounding(int leg) const;

  /// The design's working mode: for a family whose legs' inverse kinematics has two solutions
  /// each, one character a leg, '+' or '-' (which solution, as the family defines it); "" for a
  /// family whose legs have one.
  virtual std::string workingMode() const { return {}; }
  /// The same design in working mode `mode` (as workingMode writes it). Throws
  /// std::invalid_argument, with a message for the user, when `mode` is not one of the family's,
  /// and for every mode when the family has one working mode.
  virtual std::unique_ptr<Mechanism> inWorkingMode(std::string_view mode) const;
  /// What type I singularities are, in words for keys: "a leg of no length"; for a family with
  /// working modes, where a leg is stretched out or folded, the boundary of their reach.
  virtual std::string_view typeIMeaning() const { return "a leg of no length"; }
};

/// Every working mode of `mechanism`'s design, in the order "+++", "++-", "+-+", …, "---" (the
/// last leg's sign changing fastest); {""} for a family with one.
std::vector<std::string> workingModesOf(const Mechanism& mechanism);

/// Whether `pose` has the actuators' values `actuators` in `mechanism`'s working mode (to
/// `tolerance` in their units, angles modulo 360°); a free leg's actuator (NaN: any value holds
/// the pose) matches any.
bool hasActuators(const Mechanism& mechanism, const Pose& pose, const PoseVector& actuators,
                  double tolerance);

/// The working mode of `mechanism`'s design in which `pose` has the actuators' values `actuators`
/// (hasActuators), the first in workingModesOf's order (on a working mode's boundary, or where a
/// leg is free, several have them); "" for a family with one; nothing where none has them.
std::optional<std::string> workingModeWith(const Mechanism& mechanism, const Pose& pose,
                                           const PoseVector& actuators, double tolerance);

/// Bounds on det(D_ω P) and its rates from the rows' bounds, by Hadamard's inequality on each
/// term of the determinant and its derivatives (multilinear in the rows): |det| ≤ Π_i S_i,
/// |d det/dt| ≤ Σ_i A_i Π_{j≠i} S_j, |d² det/dt²| ≤ Σ_i B_i Π_{j≠i} S_j +
/// Σ_{i≠j} A_i A_j Π_{k≠i,j} S_k (S size, A rate, B acceleration).
RateBound determinantBounds(const RowBounds& rows);

/// Bounds on det Q (Mechanism::typeIIMatrix, D_ω for most families) and its rates over
/// `motion`: determinantBounds of the rows of Q with its
/// position columns scaled by ℓ (which makes the rows' parts commensurate, and the bounds near
/// the determinant's size), divided by ℓ^positionColumns; the least over ℓ = 2^k times the
/// characteristic length, k = −3 … 3.
RateBound typeIIDeterminantBound(const Mechanism& mechanism, const MotionBound& motion);

/// What the bounds say of det Q (Mechanism::typeIIMatrix) along every motion of `motion` for a
/// time `duration` from a pose where Q = `q` (typeIIMotionTest).
struct TypeIIMotionTest {
  bool nonsingular = false;  ///< Q stays invertible: no zero of det Q along any of them
  double bend = std::numeric_limits<double>::infinity();  ///< |d² det Q/dt²| along them
};

/// The test of a cell of poses (the clearance's and the figures' certificates,
/// docs/MATHEMATICS.md): with P = Q⁻¹ the rows of Q(t) P are e_i + δ_i, |δ_i| ≤ a_i t (a_i the
/// rows' rates, typeIIRowBounds), so Q stays invertible while `duration` |a| < 1 (‖Δ‖ < 1). The
/// bend is the least of typeIIDeterminantBound's, |det Q| times determinantBounds' of Q P (sizes
/// 1 + a_i t), and the deflated bound: with Q = U Σ Vᵀ and all but its smallest singular
/// direction normalised, P' = V diag(1/σ_1, …, 1/σ_{n−1}, 1/σ_{n−1}), B = Uᵀ Q P' is diag(1, …,
/// 1, σ_n/σ_{n−1}) at the start, det Q = ± det B / det P', and row j of B is Σ_i U_ij (row i of
/// Q P'), so its rates are at most Σ_i |U_ij| times those of Q P''s rows. Near the singular set,
/// where σ_n is small, the last keeps the bend near its size, which the full inverse (1/σ_n)
/// and Hadamard's inequality on Q's rows do not.
/// Where Q stays invertible and `bend` is false, the bend is not computed (infinite).
TypeIIMotionTest typeIIMotionTest(const Mechanism& mechanism, const SquareMatrix& q,
                                  const MotionBound& motion, double duration, bool bend = true);

/// adj(M), such that adj(M) M = det(M) I, from M's singular value decomposition M = U Σ Vᵀ:
/// adj(M) = det(U) det(V) V adj(Σ) Uᵀ, adj(Σ) = diag(Π_{j≠i} σ_j), sound at and near a singular M
/// (where det(M) M⁻¹ is not).
SquareMatrix adjugateOf(const SquareMatrix& m);

/// d det Q/dt = tr(adj(Q) dQ/dt) (Jacobi's formula; Q = Mechanism::typeIIMatrix) at `pose` for
/// the twist `twist`; `adjugate` is adj(Q) there.
double typeIIDeterminantRate(const Mechanism& mechanism, const Pose& pose,
                             const SquareMatrix& adjugate, const PoseVector& twist);

/// Mechanism::evaluateRow by `family`'s own poseOf, kinematics and normalisedDetDOmega: for a
/// final class F, F::evaluateRow can be { evaluateRowOf(*this, …); }, and the calls are bound
/// at compile time.
template <typename Family>
void evaluateRowOf(const Family& family, const Parametrisation& parametrisation,
                   const PoseVector& first, int axis, std::span<const double> values,
                   const PoseBatchOutputs& out) {
  PoseVector q = first;
  for (std::size_t k = 0; k < values.size(); ++k) {
    q[axis] = values[k];
    const PoseAndRates pose = family.Family::poseOf(parametrisation, q);
    const PoseKinematics kinematics = family.Family::kinematics(pose.pose);
    if (out.detDOmega) out.detDOmega[k] = kinematics.detDOmega;
    if (out.normalisedDetDOmega)
      out.normalisedDetDOmega[k] = family.Family::normalisedDetDOmega(pose.pose);
    if (out.detC) out.detC[k] = kinematics.detC;
    if (out.detE) out.detE[k] = pose.e.determinant();
    for (int i = 0; i < kinematics.actuators.size(); ++i)
      if (out.actuators[i]) out.actuators[i][k] = kinematics.actuators[i];
  }
}

/// "mm" to a power, as units are written in figures: "mm⁴", "mm⁹".
std::string millimetresToThe(int power);

/// A manipulator file's values for a family, by key, as the io layer read them: points (each
/// padded to three coordinates; the planar families' z is 0) and numbers.
struct DesignInput {
  std::map<std::string, std::vector<Vec3>> points;
  std::map<std::string, double> numbers;
  std::map<std::string, std::string> words;
};

/// The shape of a key a family reads from a manipulator file: points (rows of coordinates), a
/// number, or a word (one of `words`).
struct DesignKey {
  std::string name;
  int points = 0;     ///< the number of points (rows); 0 for a number or a word
  int dimension = 3;  ///< coordinates a point (2 for the planar families)
  bool required = true;
  std::string meaning;
  std::string unit = "mm";         ///< of the numbers: "mm", "degrees", or "" (directions)
  std::vector<std::string> words;  ///< a word's values; empty for points and numbers
};

/// A design the family cannot build: the key at fault and why.
class DesignError : public std::runtime_error {
 public:
  DesignError(std::string key, const std::string& why)
      : std::runtime_error(why), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

/// Everything loci knows about one pose of a design, computed in one call (`loci pose`).
struct MechanismPoseAnalysis {
  PoseVector coordinates;  ///< as given (mm, degrees)
  PoseAndRates pose;
  PoseKinematics kinematics;
  double detE = 1;             ///< of E (the orientation part's; 1 where E is the identity)
  double detD = 0;             ///< det D = det E · det D_ω
  double normalised = 0;       ///< normalisedDetDOmega
  double conditionNumber = 0;  ///< κ(C⁻¹ D_ω S), S = diag(ℓ I, I): unit-free; +∞ when singular
  Singularity singularity = Singularity::None;
  bool representationSingular = false;  ///< |det E| ≤ the determinant tolerance
};

MechanismPoseAnalysis analyseMechanismPose(const Mechanism& mechanism,
                                           const Parametrisation& parametrisation,
                                           const PoseVector& coordinates,
                                           const SingularityTolerance& tolerance = {});

/// κ = σ_max / σ_min of `j` (2-norm), +∞ where σ_min ≤ 2⁻⁵² σ_max (singular to working
/// precision) or j has a non-finite entry.
double conditionNumberOf(const SquareMatrix& j);

/// One row of the family table.
struct MechanismFamily {
  std::string_view name;
  std::string_view description;  ///< a sentence for `loci schema` and errors
  std::vector<DesignKey> keys;
  Capabilities capabilities;  ///< what every design of the family offers
  /// The family's default design (nothing when a file must give one).
  std::function<std::unique_ptr<Mechanism>()> makeDefault;
  /// A design from a file's values; throws DesignError.
  std::function<std::unique_ptr<Mechanism>(const DesignInput&)> make;
};

/// Every family loci knows, the paper's first.
const std::vector<MechanismFamily>& mechanismFamilies();

/// The family of that name, or nothing.
const MechanismFamily* findMechanismFamily(std::string_view name);

/// The families' names, quoted and comma-separated, for messages.
std::string mechanismFamilyNames();

}  // namespace loci
