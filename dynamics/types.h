// Vector types shared by every system.
//
// Generic code (planners, collision of trajectories, Ipopt transcription)
// sees states and controls as `StateVector` / `ControlVector`: dynamic size,
// but with a compile-time maximum, so they live on the stack and never
// allocate. Models also expose fixed-size types (e.g. KinematicCar::State)
// for their own hot loops; the two convert implicitly.
#ifndef KINOPLAN_DYNAMICS_TYPES_H_
#define KINOPLAN_DYNAMICS_TYPES_H_

#include <Eigen/Core>

namespace kinoplan {

inline constexpr int kMaxStateDim = 8;
inline constexpr int kMaxControlDim = 4;

using StateVector =
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStateDim, 1>;
using ControlVector =
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxControlDim, 1>;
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
