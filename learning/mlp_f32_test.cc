#include "learning/mlp_f32.h"

#include <cmath>
#include <random>
#include <vector>

#include "gtest/gtest.h"
#include "learning/car_model.h"
#include "learning/mlp.h"

namespace kinoplan {
namespace {

std::vector<MlpKernel> Kernels() {
  std::vector<MlpKernel> k = {MlpKernel::kPortable};
  if (CpuHasAvx2Fma()) k.push_back(MlpKernel::kAvx2Fma);
  if (CpuHasAvx512()) k.push_back(MlpKernel::kAvx512);
  return k;
}

// Widths that are not whole vectors, non-trivial biases and normalisation.
Mlp RandomNet(const std::vector<int>& sizes, Activation hidden, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Mlp net = Mlp::Create(sizes, hidden, &rng);
  std::normal_distribution<double> normal(0.0, 0.3);
  for (MlpLayer& layer : net.mutable_layers()) {
    for (Eigen::Index i = 0; i < layer.bias.size(); ++i) layer.bias[i] = normal(rng);
  }
  const int n = sizes.front(), m = sizes.back();
  EXPECT_TRUE(net.SetNormalization(Eigen::VectorXd::LinSpaced(n, -1, 2),
                                   Eigen::VectorXd::LinSpaced(n, 0.5, 3),
                                   Eigen::VectorXd::LinSpaced(m, 1, -3),
                                   Eigen::VectorXd::LinSpaced(m, 0.25, 4))
                  .ok());
  return net;
}

// max_i |y_f32 - y_f64|_i / output_std_i over `inputs` (columns).
double MaxScaledError(const Mlp& net, const MlpF32& fast, const Eigen::MatrixXd& inputs) {
  MlpWorkspace ws(net);
  MlpF32Workspace fws(fast);
  Eigen::VectorXd y(net.output_dim()), yf(net.output_dim());
  double worst = 0;
  for (Eigen::Index c = 0; c < inputs.cols(); ++c) {
    net.Evaluate(inputs.col(c), &ws, y);
    fast.Evaluate(inputs.col(c).data(), &fws, yf.data());
    worst = std::max(worst, ((yf - y).cwiseQuotient(net.output_std())).cwiseAbs().maxCoeff());
  }
  return worst;
}

class MlpF32ActivationTest : public ::testing::TestWithParam<Activation> {};

TEST_P(MlpF32ActivationTest, MatchesFloat64WithinFloatRounding) {
  const Mlp net = RandomNet({3, 7, 13, 70, 2}, GetParam(), 11);
  std::mt19937_64 rng(12);
  Eigen::MatrixXd x = Eigen::MatrixXd::Random(3, 500) * 6.0;
  for (MlpKernel k : Kernels()) {
    const MlpF32 fast(net, k);
    EXPECT_EQ(fast.kernel(), k);
    // Float rounding of ~100 terms, relative to the output's scale; an
    // error in the padding, the layout or tanh would be O(1).
    EXPECT_LT(MaxScaledError(net, fast, x), 2e-5) << MlpKernelName(k);
  }
}

TEST_P(MlpF32ActivationTest, BatchEqualsSingleEvaluationsBitForBit) {
  const Mlp net = RandomNet({5, 16, 9, 3}, GetParam(), 21);
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(5, 37) * 3.0;
  for (MlpKernel k : Kernels()) {
    const MlpF32 fast(net, k);
    MlpF32Workspace ws(fast);
    Eigen::MatrixXd Y(3, 37);
    fast.EvaluateBatch(X, &ws, Y);
    for (Eigen::Index c = 0; c < X.cols(); ++c) {
      double y[3];
      fast.Evaluate(X.col(c).data(), &ws, y);
      for (int i = 0; i < 3; ++i) EXPECT_EQ(Y(i, c), y[i]);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Activations, MlpF32ActivationTest,
                         ::testing::Values(Activation::kTanh, Activation::kRelu,
                                           Activation::kIdentity));

// tanh's saturation and its small-argument branch: one tanh unit with a
// large weight, over inputs from -40 to 40 (|z| up to 400).
TEST(MlpF32Test, TanhAcrossItsRange) {
  std::mt19937_64 rng(1);
  Mlp net = Mlp::Create({1, 1, 1}, Activation::kTanh, &rng);
  net.mutable_layers()[0].weight(0, 0) = 10.0;
  net.mutable_layers()[1].weight(0, 0) = 1.0;
  ASSERT_TRUE(net.Validate().ok());
  for (MlpKernel k : Kernels()) {
    const MlpF32 fast(net, k);
    MlpF32Workspace ws(fast);
    for (double x = -40; x <= 40; x += 0.00137) {
      double y;
      fast.Evaluate(&x, &ws, &y);
      const double z = static_cast<double>(static_cast<float>(10.0 * x));
      EXPECT_NEAR(y, std::tanh(z), 1e-6 * std::max(1e-3, std::abs(std::tanh(z))))
          << "x = " << x << " " << MlpKernelName(k);
      ASSERT_LE(std::abs(y), 1.0);
    }
  }
}

// The kernels compute the same function (they differ in FMA rounding and,
// for AVX-512, in the order of the sums): each against the portable one.
TEST(MlpF32Test, KernelsAgree) {
  if (Kernels().size() < 2) GTEST_SKIP() << "only the portable kernel runs on this CPU";
  const Mlp net = RandomNet({3, 64, 64, 64, 2}, Activation::kTanh, 31);
  const MlpF32 portable(net, MlpKernel::kPortable);
  MlpF32Workspace wp(portable);
  const Eigen::MatrixXd X = Eigen::MatrixXd::Random(3, 200) * 4.0;
  for (MlpKernel k : Kernels()) {
    if (k == MlpKernel::kPortable) continue;
    const MlpF32 fast(net, k);
    MlpF32Workspace wf(fast);
    double worst = 0;
    for (Eigen::Index c = 0; c < X.cols(); ++c) {
      double yp[2], yf[2];
      portable.Evaluate(X.col(c).data(), &wp, yp);
      fast.Evaluate(X.col(c).data(), &wf, yf);
      for (int i = 0; i < 2; ++i) {
        worst = std::max(worst, std::abs(yp[i] - yf[i]) / net.output_std()[i]);
      }
    }
    EXPECT_LT(worst, 1e-5) << MlpKernelName(k);
    EXPECT_GT(worst, 0.0) << MlpKernelName(k) << ": not a different kernel?";
  }
}

// kAuto picks the best kernel the CPU runs; the others are refused (CHECK)
// where the CPU lacks them.
TEST(MlpF32Test, AutoPicksTheBestSupportedKernel) {
  const Mlp net = RandomNet({3, 8, 2}, Activation::kTanh, 41);
  const MlpKernel best = CpuHasAvx512()   ? MlpKernel::kAvx512
                         : CpuHasAvx2Fma() ? MlpKernel::kAvx2Fma
                                           : MlpKernel::kPortable;
  EXPECT_EQ(BestMlpKernel(), best);
  EXPECT_EQ(MlpF32(net).kernel(), best);
  EXPECT_TRUE(CpuSupports(MlpKernel::kPortable));
  EXPECT_EQ(CpuSupports(MlpKernel::kAvx512), CpuHasAvx512());
  EXPECT_EQ(CpuSupports(MlpKernel::kAvx2Fma), CpuHasAvx2Fma());
  EXPECT_STREQ(MlpKernelName(MlpKernel::kAvx512), "avx512");
}

// The shipped car models over their training ranges (features of states
// drawn from the data set's ranges, target at the origin): the figure the
// headers quote.
TEST(MlpF32Test, ShippedCarModels) {
  absl::StatusOr<std::string> dir = FindShippedCarModels();
  ASSERT_TRUE(dir.ok()) << dir.status();
  absl::StatusOr<CarPffModels> models = LoadCarPffModels(*dir);
  ASSERT_TRUE(models.ok()) << models.status();
  const CarModelConditions cond = ModelConditions(*models);
  std::mt19937_64 rng(3);
  const int n = 10000, dim = CarFeatureDim(models->features);
  Eigen::MatrixXd f(dim, n);
  for (int c = 0; c < n; ++c) {
    double state[4];
    for (int j = 0; j < 4; ++j) {
      state[j] = std::uniform_real_distribution<double>(cond.sample_lower[j],
                                                        cond.sample_upper[j])(rng);
    }
    CarFeatures(models->features, state, Eigen::Vector2d::Zero(), f.col(c).data());
  }
  for (MlpKernel k : Kernels()) {
    const double ec = MaxScaledError(models->controller, MlpF32(models->controller, k), f);
    const double ej = MaxScaledError(models->cost_to_go, MlpF32(models->cost_to_go, k), f);
    std::printf("%s: controller %.3g, cost-to-go %.3g (max error / output std)\n",
                MlpKernelName(k), ec, ej);
    EXPECT_LT(ec, 2e-5);
    EXPECT_LT(ej, 2e-5);
  }
}

}  // namespace
}  // namespace kinoplan
