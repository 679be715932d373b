// The one instantiation of Eigen::EigenSolver in the project (see
// adrc_sim/state_space.hpp).
#include <Eigen/Eigenvalues>

#include "adrc_sim/state_space.hpp"

namespace adrc_sim {

Eigen::VectorXcd eigenvalues(const Eigen::MatrixXd& a) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
}

}  // namespace adrc_sim
