#include "learning/trainer.h"

#include <cmath>
#include <random>

#include "gtest/gtest.h"

namespace kinoplan {
namespace {

// y = (sin(2x), x^2 / 4) on [-2, 2], with a little noise.
TrainingData SineData(int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-2, 2);
  std::normal_distribution<double> noise(0.0, 0.01);
  TrainingData data;
  data.inputs.resize(1, n);
  data.targets.resize(2, n);
  for (int i = 0; i < n; ++i) {
    const double x = u(rng);
    data.inputs(0, i) = x;
    data.targets(0, i) = std::sin(2 * x) + noise(rng);
    data.targets(1, i) = 0.25 * x * x + noise(rng);
  }
  return data;
}

TrainerOptions FastOptions() {
  TrainerOptions options;
  options.max_epochs = 30;
  options.batch_size = 64;
  options.learning_rate = 3e-3;
  options.patience = 30;
  options.seed = 5;
  return options;
}

TEST(TrainerTest, TrainingLowersValidationLoss) {
  const TrainingData data = SineData(2000, 1);
  std::mt19937_64 rng(2);
  Mlp net = Mlp::Create({1, 32, 32, 2}, Activation::kTanh, &rng);
  std::vector<EpochReport> reports;
  absl::StatusOr<TrainingSummary> s = TrainMlp(data, FastOptions(), &net,
                                               [&](const EpochReport& r) { reports.push_back(r); });
  ASSERT_TRUE(s.ok()) << s.status();
  ASSERT_EQ(static_cast<int>(reports.size()), s->epochs);
  ASSERT_GE(reports.size(), 2u);
  EXPECT_LT(s->best_validation_loss, 0.2 * reports.front().validation_loss);
  EXPECT_LT(s->best_validation_loss, 0.02);  // normalised units: R^2 > 0.98
  EXPECT_EQ(s->train_samples + s->validation_samples, 2000);
  EXPECT_NEAR(s->validation_samples, 200, 1);
  for (const EpochReport& r : reports) {
    EXPECT_GE(r.eta_s, 0.0);
    EXPECT_LE(r.best_validation_loss, r.validation_loss);
  }
  // The returned net is the best epoch's: its validation loss is the best.
  MlpWorkspace ws(net);
  double err = 0;
  for (int i = 0; i < 100; ++i) {
    const double x = -2 + 4 * (i + 0.5) / 100;
    Eigen::VectorXd in(1), out(2);
    in << x;
    net.Evaluate(in, &ws, out);
    err = std::max(err, std::abs(out[0] - std::sin(2 * x)));
  }
  EXPECT_LT(err, 0.15);
}

TEST(TrainerTest, SameSeedGivesBitIdenticalWeightsWhateverTheThreads) {
  const TrainingData data = SineData(1000, 3);
  Mlp nets[3];
  const int threads[3] = {1, 2, 2};
  for (int k = 0; k < 3; ++k) {
    std::mt19937_64 rng(4);
    nets[k] = Mlp::Create({1, 16, 16, 2}, Activation::kTanh, &rng);
    TrainerOptions options = FastOptions();
    options.max_epochs = 5;
    options.num_threads = threads[k];
    ASSERT_TRUE(TrainMlp(data, options, &nets[k]).ok());
  }
  EXPECT_TRUE(nets[0] == nets[1]);
  EXPECT_TRUE(nets[1] == nets[2]);
  // A different seed changes them.
  std::mt19937_64 rng(4);
  Mlp other = Mlp::Create({1, 16, 16, 2}, Activation::kTanh, &rng);
  TrainerOptions options = FastOptions();
  options.max_epochs = 5;
  options.seed = 6;
  ASSERT_TRUE(TrainMlp(data, options, &other).ok());
  EXPECT_FALSE(other == nets[0]);
}

class GradientTest : public ::testing::TestWithParam<Activation> {};

TEST_P(GradientTest, BackpropMatchesFiniteDifferences) {
  std::mt19937_64 rng(7);
  Mlp net = Mlp::Create({3, 6, 5, 2}, GetParam(), &rng);
  std::normal_distribution<double> normal;
  for (MlpLayer& layer : net.mutable_layers()) {
    for (Eigen::Index i = 0; i < layer.bias.size(); ++i) layer.bias[i] = 0.3 * normal(rng);
  }
  ASSERT_TRUE(net.SetNormalization(Eigen::Vector3d(0.1, 0, -1), Eigen::Vector3d(1, 2, 0.5),
                                   Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0.5))
                  .ok());
  Eigen::MatrixXd X(3, 9), Y(2, 9);
  for (Eigen::Index i = 0; i < X.size(); ++i) X(i) = normal(rng);
  for (Eigen::Index i = 0; i < Y.size(); ++i) Y(i) = normal(rng);
  const Eigen::Vector2d w(1.0, 3.0);
  std::vector<MlpLayer> grad;
  MseLossAndGradient(net, X, Y, w, &grad);
  const double h = 1e-6;
  for (int l = 0; l < net.num_layers(); ++l) {
    for (int which = 0; which < 2; ++which) {
      const Eigen::Index size = which == 0 ? net.layers()[l].weight.size()
                                           : net.layers()[l].bias.size();
      for (Eigen::Index i = 0; i < size; ++i) {
        double& p = which == 0 ? net.mutable_layers()[l].weight(i)
                               : net.mutable_layers()[l].bias(i);
        const double saved = p;
        p = saved + h;
        const double lp = MseLossAndGradient(net, X, Y, w, nullptr);
        p = saved - h;
        const double lm = MseLossAndGradient(net, X, Y, w, nullptr);
        p = saved;
        const double fd = (lp - lm) / (2 * h);
        const double g = which == 0 ? grad[l].weight(i) : grad[l].bias(i);
        // ReLU kinks make a few differences one-sided; tanh is smooth.
        EXPECT_NEAR(g, fd, 1e-6 * (1 + std::abs(fd))) << "layer " << l << " " << which
                                                      << " " << i;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Activations, GradientTest,
                         ::testing::Values(Activation::kTanh, Activation::kRelu,
                                           Activation::kIdentity));

TEST(TrainerTest, GroupsStayInOneSplit) {
  TrainingData data = SineData(600, 9);
  for (int i = 0; i < 600; ++i) data.groups.push_back(i / 20);  // 30 groups of 20
  std::mt19937_64 rng(2);
  Mlp net = Mlp::Create({1, 8, 2}, Activation::kTanh, &rng);
  TrainerOptions options = FastOptions();
  options.max_epochs = 2;
  options.validation_fraction = 0.2;
  absl::StatusOr<TrainingSummary> s = TrainMlp(data, options, &net);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->validation_samples, 6 * 20);  // whole groups
}

TEST(TrainerTest, EarlyStoppingWithPatience) {
  const TrainingData data = SineData(400, 10);
  std::mt19937_64 rng(2);
  Mlp net = Mlp::Create({1, 8, 2}, Activation::kTanh, &rng);
  TrainerOptions options = FastOptions();
  options.max_epochs = 1000;
  options.patience = 3;
  options.learning_rate = 0.05;  // noisy: it plateaus fast
  absl::StatusOr<TrainingSummary> s = TrainMlp(data, options, &net);
  ASSERT_TRUE(s.ok()) << s.status();
  EXPECT_EQ(s->stop_reason, "patience");
  EXPECT_EQ(s->epochs, s->best_epoch + 1 + options.patience);
}

TEST(TrainerTest, BadInputIsRefused) {
  TrainingData data = SineData(100, 1);
  std::mt19937_64 rng(2);
  Mlp net = Mlp::Create({2, 8, 2}, Activation::kTanh, &rng);  // wrong input size
  EXPECT_FALSE(TrainMlp(data, FastOptions(), &net).ok());
  Mlp ok_net = Mlp::Create({1, 8, 2}, Activation::kTanh, &rng);
  TrainerOptions bad = FastOptions();
  bad.learning_rate = -1;
  EXPECT_FALSE(bad.Validate().ok());
  EXPECT_FALSE(TrainMlp(data, bad, &ok_net).ok());
  bad = FastOptions();
  bad.validation_fraction = 0;
  EXPECT_FALSE(bad.Validate().ok());
  data.targets(0, 5) = std::nan("");
  EXPECT_FALSE(TrainMlp(data, FastOptions(), &ok_net).ok());
}

}  // namespace
}  // namespace kinoplan
