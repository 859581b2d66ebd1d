#include "learning/mlp.h"

#include <random>

#include "gtest/gtest.h"

namespace kinoplan {
namespace {

Mlp RandomNet(Activation hidden, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Mlp net = Mlp::Create({3, 7, 5, 2}, hidden, &rng);
  // Non-trivial biases and normalisation.
  std::normal_distribution<double> normal(0.0, 0.3);
  for (MlpLayer& layer : net.mutable_layers()) {
    for (Eigen::Index i = 0; i < layer.bias.size(); ++i) layer.bias[i] = normal(rng);
  }
  EXPECT_TRUE(net.SetNormalization(Eigen::Vector3d(0.5, -1, 2), Eigen::Vector3d(2, 0.5, 3),
                                   Eigen::Vector2d(1, -3), Eigen::Vector2d(0.25, 4))
                  .ok());
  return net;
}

// The network written out by hand, as a reference.
Eigen::VectorXd Reference(const Mlp& net, const Eigen::VectorXd& x) {
  Eigen::VectorXd a = (x - net.input_mean()).cwiseQuotient(net.input_std());
  for (const MlpLayer& layer : net.layers()) {
    Eigen::VectorXd z = layer.weight * a + layer.bias;
    for (Eigen::Index i = 0; i < z.size(); ++i) {
      if (layer.activation == Activation::kTanh) z[i] = std::tanh(z[i]);
      if (layer.activation == Activation::kRelu) z[i] = std::max(0.0, z[i]);
    }
    a = z;
  }
  return net.output_mean() + net.output_std().cwiseProduct(a);
}

class MlpActivationTest : public ::testing::TestWithParam<Activation> {};

TEST_P(MlpActivationTest, EvaluateMatchesHandWrittenForwardPass) {
  const Mlp net = RandomNet(GetParam(), 3);
  ASSERT_TRUE(net.Validate().ok()) << net.Validate();
  MlpWorkspace ws(net);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd x(3);
    x << u(rng), u(rng), u(rng);
    Eigen::VectorXd y(2);
    net.Evaluate(x, &ws, y);
    EXPECT_LT((y - Reference(net, x)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST_P(MlpActivationTest, BatchEqualsSingleEvaluations) {
  const Mlp net = RandomNet(GetParam(), 4);
  MlpWorkspace ws(net);
  MlpBatchWorkspace bws(net, 32);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int n : {1, 5, 32}) {
    Eigen::MatrixXd X(3, n), Y(2, n);
    for (Eigen::Index i = 0; i < X.size(); ++i) X(i) = u(rng);
    net.EvaluateBatch(X, &bws, Y);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd y(2);
      net.Evaluate(X.col(i), &ws, y);
      EXPECT_LT((Y.col(i) - y).cwiseAbs().maxCoeff(), 1e-12) << n << " " << i;
    }
  }
}

TEST_P(MlpActivationTest, JacobianMatchesCentralDifferences) {
  const Mlp net = RandomNet(GetParam(), 8);
  MlpWorkspace ws(net);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd x(3), y(2), y0(2), yp(2), ym(2);
    x << u(rng), u(rng), u(rng);
    Eigen::MatrixXd J(2, 3);
    net.EvaluateWithJacobian(x, &ws, y, J);
    net.Evaluate(x, &ws, y0);
    EXPECT_LT((y - y0).cwiseAbs().maxCoeff(), 1e-12);
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Eigen::VectorXd xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      net.Evaluate(xp, &ws, yp);
      net.Evaluate(xm, &ws, ym);
      const Eigen::VectorXd fd = (yp - ym) / (2 * h);
      EXPECT_LT((J.col(j) - fd).cwiseAbs().maxCoeff(), 1e-6 * (1 + fd.norm())) << j;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Activations, MlpActivationTest,
                         ::testing::Values(Activation::kTanh, Activation::kRelu));

TEST(MlpTest, ShapeAccessors) {
  std::mt19937_64 rng(1);
  const Mlp net = Mlp::Create({6, 64, 32, 2}, Activation::kTanh, &rng);
  EXPECT_EQ(net.input_dim(), 6);
  EXPECT_EQ(net.output_dim(), 2);
  EXPECT_EQ(net.num_layers(), 3);
  EXPECT_EQ(net.max_width(), 64);
  EXPECT_EQ(net.multiply_adds(), 6 * 64 + 64 * 32 + 32 * 2);
  EXPECT_EQ(net.num_parameters(), 6 * 64 + 64 + 64 * 32 + 32 + 32 * 2 + 2);
  EXPECT_EQ(net.sizes(), (std::vector<int>{6, 64, 32, 2}));
}

TEST(MlpTest, SameSeedSameWeightsDifferentSeedDifferentWeights) {
  std::mt19937_64 a(11), b(11), c(12);
  const Mlp na = Mlp::Create({3, 8, 1}, Activation::kTanh, &a);
  const Mlp nb = Mlp::Create({3, 8, 1}, Activation::kTanh, &b);
  const Mlp nc = Mlp::Create({3, 8, 1}, Activation::kTanh, &c);
  EXPECT_TRUE(na == nb);
  EXPECT_FALSE(na == nc);
}

TEST(MlpTest, ValidateRefusesBrokenShapesAndBadNormalisation) {
  std::mt19937_64 rng(1);
  Mlp net = Mlp::Create({3, 4, 2}, Activation::kTanh, &rng);
  EXPECT_FALSE(net.SetNormalization(Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2),
                                    Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2))
                   .ok());
  EXPECT_FALSE(net.SetNormalization(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3),
                                    Eigen::VectorXd::Zero(2), Eigen::VectorXd::Ones(2))
                   .ok());
  Mlp broken = net;
  broken.mutable_layers()[1].weight.resize(2, 5);
  broken.mutable_layers()[1].weight.setZero();
  EXPECT_FALSE(broken.Validate().ok());
  Mlp nonlinear_output = net;
  nonlinear_output.mutable_layers()[1].activation = Activation::kTanh;
  EXPECT_FALSE(nonlinear_output.Validate().ok());
  Mlp nan = net;
  nan.mutable_layers()[0].bias[0] = std::nan("");
  EXPECT_FALSE(nan.Validate().ok());
}

}  // namespace
}  // namespace kinoplan
