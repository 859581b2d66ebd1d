// Vector types shared by every system.
//
// Generic code (planners, collision of trajectories, Ipopt transcription)
// sees states and controls as `StateVector` / `ControlVector`: dynamic size,
// but with a compile-time maximum, so they live on the stack and never
// allocate. Models also expose fixed-size types (e.g. KinematicCar::State)
// for their own hot loops; the two convert implicitly.
//
// Both are Eigen::DontAlign: with AVX-512 (`--config=bench`) Eigen would
// align them to 64 bytes, making a StateVector 128 bytes for its 72 and
// sending every std::vector of them (each trajectory's x and u) through
// aligned operator new, i.e. glibc's slow memalign path. Unaligned loads
// cost nothing on the CPUs we build for; plans are bit-identical (default build, 144 runs,
// docs/results/issue9/dev7/plan_check.sh); DI FMT*PFF, 1000 samples: see
// the README's performance table.
#ifndef KINOPLAN_DYNAMICS_TYPES_H_
#define KINOPLAN_DYNAMICS_TYPES_H_

#include <Eigen/Core>

namespace kinoplan {

inline constexpr int kMaxStateDim = 8;
inline constexpr int kMaxControlDim = 4;

using StateVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor | Eigen::DontAlign,
                                  kMaxStateDim, 1>;
using ControlVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor | Eigen::DontAlign,
                                    kMaxControlDim, 1>;
// df/dx (n x n) and df/du (n x m).
using StateJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
                                    Eigen::ColMajor, kMaxStateDim, kMaxStateDim>;
using ControlJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic,
                                      Eigen::ColMajor, kMaxStateDim, kMaxControlDim>;
// A symmetric matrix over the stacked (x, u) of one point ((n + m) x (n + m)),
// e.g. System::WeightedHessian.
inline constexpr int kMaxPointDim = kMaxStateDim + kMaxControlDim;
using PointHessian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                   kMaxPointDim, kMaxPointDim>;

}  // namespace kinoplan

#endif  // KINOPLAN_DYNAMICS_TYPES_H_
