// Minibatch Adam on the mean-squared error, with a validation split and
// early stopping.
//
//   TrainingData data;                 // columns are samples
//   data.inputs = X;                   // input_dim x N
//   data.targets = Y;                  // output_dim x N
//   TrainerOptions options;            // defaults are sensible
//   options.seed = 7;
//   std::mt19937_64 rng(options.seed);
//   Mlp net = Mlp::Create({3, 64, 64, 2}, Activation::kTanh, &rng);
//   absl::StatusOr<TrainingSummary> s = TrainMlp(data, options, &net,
//       [](const EpochReport& r) { /* a tool prints r */ });
//
// The loss, in the network's normalised output units y_n = (y - mean) / std:
//   L = 1/(B m) sum_{samples} sum_{j < m} w_j (f_n(x)_j - y_n,j)^2,
// w = options.output_weights (all 1 when empty). Gradients by backprop.
// With fit_normalization, the input / output mean and std of the training
// split are stored in the network first (a std below 1e-12 becomes 1).
//
// Schedule: each epoch visits the training split in a fresh random order in
// minibatches; the learning rate is lr0 * decay^epoch (floored). After each
// epoch the validation loss is measured; the weights of the best epoch are
// kept, and training stops after `patience` epochs without improvement (or
// at max_epochs / the time limit). The network returned is the best one.
//
// Determinism: everything random comes from options.seed. Each minibatch is
// split into `num_chunks` fixed column ranges whose gradients are computed
// independently (on up to num_threads threads) and summed in chunk order, so
// the weights are bit-identical for a seed whatever num_threads is.
#ifndef KINOPLAN_LEARNING_TRAINER_H_
#define KINOPLAN_LEARNING_TRAINER_H_

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "learning/mlp.h"

namespace kinoplan {

struct TrainingData {
  Eigen::MatrixXd inputs;   // input_dim x N, raw units
  Eigen::MatrixXd targets;  // output_dim x N, raw units
  // Optional, size N: samples with the same group id (e.g. the trajectory
  // they come from) land in the same split, so validation is on unseen
  // groups. Empty: samples are split individually.
  std::vector<int> groups;
};

struct TrainerOptions {
  int max_epochs = 200;              // upper bound on passes over the training split
  int batch_size = 256;              // samples per Adam step
  double learning_rate = 1e-3;       // Adam step size at epoch 0
  double learning_rate_decay = 0.98; // multiplied into the rate after every epoch, (0, 1]
  double min_learning_rate = 1e-5;   // floor of the decayed rate
  double beta1 = 0.9;                // Adam first-moment decay
  double beta2 = 0.999;              // Adam second-moment decay
  double epsilon = 1e-8;             // Adam denominator guard
  double validation_fraction = 0.1;  // share of samples (or groups) held out, (0, 0.9]
  int patience = 20;                 // epochs without validation improvement before stopping
  bool fit_normalization = true;     // set the net's normalisation from the training split
  Eigen::VectorXd output_weights;    // per-output weights w_j > 0; empty = all 1
  uint64_t seed = 1;                 // split, shuffling; bit-identical results per seed
  int num_threads = 2;               // threads computing chunk gradients (results do not depend on it)
  int num_chunks = 8;                // fixed split of each minibatch (results DO depend on it)
  double time_limit_s = std::numeric_limits<double>::infinity();  // wall-clock budget

  absl::Status Validate() const;
};

// Reported after every epoch.
struct EpochReport {
  int epoch = 0;                      // 0-based
  int max_epochs = 0;
  double train_loss = 0.0;            // mean minibatch loss over the epoch
  double validation_loss = 0.0;       // loss on the validation split after the epoch
  double best_validation_loss = 0.0;  // best so far (this epoch included)
  double learning_rate = 0.0;         // rate used during the epoch
  double elapsed_s = 0.0;             // since TrainMlp started
  double eta_s = 0.0;                 // estimate of the remaining time (to max_epochs)
  bool improved = false;              // this epoch is the new best
};

struct TrainingSummary {
  int epochs = 0;                     // epochs run
  int best_epoch = -1;                // epoch whose weights were kept
  double best_validation_loss = 0.0;
  double final_train_loss = 0.0;      // train loss of the last epoch
  int train_samples = 0;
  int validation_samples = 0;
  double wall_s = 0.0;
  std::string stop_reason;            // "patience", "max_epochs" or "time_limit"
};

// Trains `net` in place (its shape must match the data). InvalidArgument on
// bad options or data (sizes, non-finite values, too few samples).
absl::StatusOr<TrainingSummary> TrainMlp(
    const TrainingData& data, const TrainerOptions& options, Mlp* net,
    const std::function<void(const EpochReport&)>& progress = {});

// The loss above and its gradient w.r.t. every weight and bias (gradient has
// the net's layer shapes), for raw inputs / targets as columns, using the
// net's own normalisation. For tests (a finite-difference check) and custom
// loops; allocates.
double MseLossAndGradient(const Mlp& net, const Eigen::MatrixXd& inputs,
                          const Eigen::MatrixXd& targets,
                          const Eigen::VectorXd& output_weights,
                          std::vector<MlpLayer>* gradient);

}  // namespace kinoplan

#endif  // KINOPLAN_LEARNING_TRAINER_H_
