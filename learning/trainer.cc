#include "learning/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <numeric>
#include <random>
#include <thread>
#include <unordered_map>

#include "absl/strings/str_cat.h"
#include "base/check.h"

namespace kinoplan {
namespace {

// Fixed pool: Run(n, fn) calls fn(0..n-1), task i on thread i % size (the
// caller is thread 0). Tasks write disjoint outputs, so results do not depend
// on the number of threads.
class ThreadPool {
 public:
  explicit ThreadPool(int threads) : size_(std::max(1, threads)) {
    for (int t = 1; t < size_; ++t) workers_.emplace_back([this, t] { Loop(t); });
  }
  ~ThreadPool() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
      ++generation_;
    }
    wake_.notify_all();
    for (std::thread& w : workers_) w.join();
  }

  void Run(int tasks, const std::function<void(int)>& fn) {
    if (size_ == 1) {
      for (int i = 0; i < tasks; ++i) fn(i);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      fn_ = &fn;
      tasks_ = tasks;
      pending_ = size_ - 1;
      ++generation_;
    }
    wake_.notify_all();
    for (int i = 0; i < tasks; i += size_) fn(i);
    std::unique_lock<std::mutex> lock(mu_);
    done_.wait(lock, [this] { return pending_ == 0; });
  }

 private:
  void Loop(int t) {
    uint64_t seen = 0;
    while (true) {
      const std::function<void(int)>* fn;
      int tasks;
      {
        std::unique_lock<std::mutex> lock(mu_);
        wake_.wait(lock, [&] { return generation_ != seen; });
        seen = generation_;
        if (stop_) return;
        fn = fn_;
        tasks = tasks_;
      }
      for (int i = t; i < tasks; i += size_) (*fn)(i);
      {
        std::lock_guard<std::mutex> lock(mu_);
        --pending_;
      }
      done_.notify_one();
    }
  }

  const int size_;
  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* fn_ = nullptr;
  int tasks_ = 0;
  int pending_ = 0;
  uint64_t generation_ = 0;
  bool stop_ = false;
};

// Buffers for the forward / backward pass over up to `capacity` columns.
struct ChunkWorkspace {
  std::vector<Eigen::MatrixXd> act;    // act[l]: output of layer l (act[0] = input), n_l x cap
  std::vector<Eigen::MatrixXd> delta;  // delta[l]: dL/dz of layer l+1, n_{l+1} x cap
  std::vector<MlpLayer> grad;          // same shapes as the net's layers
  double loss = 0.0;

  ChunkWorkspace(const Mlp& net, int capacity) {
    const std::vector<int> sizes = net.sizes();
    for (int n : sizes) act.emplace_back(n, capacity);
    for (size_t l = 1; l < sizes.size(); ++l) delta.emplace_back(sizes[l], capacity);
    grad = net.layers();
  }
};

// Forward pass over the columns of Xn (normalised inputs); returns
// sum_cols sum_j w_j (out - Yn)^2 * scale and, when `backward`, writes the
// gradient of that quantity into ws->grad.
double ChunkLossAndGradient(const Mlp& net, const Eigen::Ref<const Eigen::MatrixXd>& Xn,
                            const Eigen::Ref<const Eigen::MatrixXd>& Yn,
                            const Eigen::VectorXd& w, double scale, bool backward,
                            ChunkWorkspace* ws) {
  const Eigen::Index cols = Xn.cols();
  const std::vector<MlpLayer>& layers = net.layers();
  const int L = static_cast<int>(layers.size());
  if (cols == 0) {
    if (backward) {
      for (MlpLayer& g : ws->grad) {
        g.weight.setZero();
        g.bias.setZero();
      }
    }
    return 0.0;
  }
  ws->act[0].leftCols(cols) = Xn;
  for (int l = 0; l < L; ++l) {
    const MlpLayer& layer = layers[l];
    auto z = ws->act[l + 1].leftCols(cols);
    z.noalias() = layer.weight * ws->act[l].leftCols(cols);
    z.colwise() += layer.bias;
    ApplyActivation(layer.activation, z);
  }
  auto out = ws->act[L].leftCols(cols);
  auto d = ws->delta[L - 1].leftCols(cols);
  d = out - Yn;
  const double loss = scale * (w.asDiagonal() * d.cwiseAbs2()).sum();
  if (!backward) return loss;
  d = (2.0 * scale) * (w.asDiagonal() * d);
  for (int l = L - 1; l >= 0; --l) {
    auto dl = ws->delta[l].leftCols(cols);
    const auto a_prev = ws->act[l].leftCols(cols);
    ws->grad[l].weight.noalias() = dl * a_prev.transpose();
    ws->grad[l].bias = dl.rowwise().sum();
    if (l == 0) break;
    auto dprev = ws->delta[l - 1].leftCols(cols);
    dprev.noalias() = layers[l].weight.transpose() * dl;
    switch (layers[l - 1].activation) {
      case Activation::kIdentity:
        break;
      case Activation::kTanh:
        dprev.array() *= 1.0 - a_prev.array().square();
        break;
      case Activation::kRelu:
        dprev.array() *= (a_prev.array() > 0.0).cast<double>();
        break;
    }
  }
  return loss;
}

Eigen::VectorXd Std(const Eigen::MatrixXd& m, const Eigen::VectorXd& mean) {
  Eigen::VectorXd s =
      ((m.colwise() - mean).cwiseAbs2().rowwise().sum() / std::max<Eigen::Index>(1, m.cols()))
          .cwiseSqrt();
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (!(s[i] >= 1e-12)) s[i] = 1.0;
  }
  return s;
}

Eigen::MatrixXd Gather(const Eigen::MatrixXd& m, const std::vector<int>& idx) {
  Eigen::MatrixXd out(m.rows(), static_cast<Eigen::Index>(idx.size()));
  for (size_t k = 0; k < idx.size(); ++k) out.col(k) = m.col(idx[k]);
  return out;
}

}  // namespace

absl::Status TrainerOptions::Validate() const {
  const auto bad = [](const std::string& field, const std::string& why) {
    return absl::InvalidArgumentError(absl::StrCat("trainer options: ", field, " ", why));
  };
  if (max_epochs < 1) return bad("max_epochs", "must be >= 1");
  if (batch_size < 1) return bad("batch_size", "must be >= 1");
  if (!(learning_rate > 0) || !std::isfinite(learning_rate)) {
    return bad("learning_rate", "must be finite and > 0");
  }
  if (!(learning_rate_decay > 0 && learning_rate_decay <= 1)) {
    return bad("learning_rate_decay", "must be in (0, 1]");
  }
  if (!(min_learning_rate >= 0)) return bad("min_learning_rate", "must be >= 0");
  if (!(beta1 >= 0 && beta1 < 1) || !(beta2 >= 0 && beta2 < 1)) {
    return bad("beta1/beta2", "must be in [0, 1)");
  }
  if (!(epsilon > 0)) return bad("epsilon", "must be > 0");
  if (!(validation_fraction > 0 && validation_fraction <= 0.9)) {
    return bad("validation_fraction", "must be in (0, 0.9]");
  }
  if (patience < 1) return bad("patience", "must be >= 1");
  if (output_weights.size() > 0 &&
      (!output_weights.allFinite() || (output_weights.array() <= 0).any())) {
    return bad("output_weights", "must be finite and > 0");
  }
  if (num_threads < 1) return bad("num_threads", "must be >= 1");
  if (num_chunks < 1) return bad("num_chunks", "must be >= 1");
  if (!(time_limit_s > 0)) return bad("time_limit_s", "must be > 0");
  return absl::OkStatus();
}

double MseLossAndGradient(const Mlp& net, const Eigen::MatrixXd& inputs,
                          const Eigen::MatrixXd& targets,
                          const Eigen::VectorXd& output_weights,
                          std::vector<MlpLayer>* gradient) {
  KINOPLAN_CHECK(inputs.rows() == net.input_dim() && targets.rows() == net.output_dim());
  KINOPLAN_CHECK(inputs.cols() == targets.cols() && inputs.cols() > 0);
  const Eigen::VectorXd w = output_weights.size() == 0
                                ? Eigen::VectorXd::Ones(net.output_dim())
                                : output_weights;
  const Eigen::MatrixXd xn =
      (inputs.colwise() - net.input_mean()).array().colwise() / net.input_std().array();
  const Eigen::MatrixXd yn =
      (targets.colwise() - net.output_mean()).array().colwise() / net.output_std().array();
  ChunkWorkspace ws(net, static_cast<int>(inputs.cols()));
  const double scale = 1.0 / (static_cast<double>(inputs.cols()) * net.output_dim());
  const double loss =
      ChunkLossAndGradient(net, xn, yn, w, scale, gradient != nullptr, &ws);
  if (gradient != nullptr) *gradient = ws.grad;
  return loss;
}

absl::StatusOr<TrainingSummary> TrainMlp(
    const TrainingData& data, const TrainerOptions& options, Mlp* net,
    const std::function<void(const EpochReport&)>& progress) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(Clock::now() - start).count();
  };
  if (absl::Status s = options.Validate(); !s.ok()) return s;
  KINOPLAN_CHECK(net != nullptr);
  if (absl::Status s = net->Validate(); !s.ok()) return s;
  const Eigen::Index n = data.inputs.cols();
  if (data.inputs.rows() != net->input_dim() || data.targets.rows() != net->output_dim() ||
      data.targets.cols() != n) {
    return absl::InvalidArgumentError(absl::StrCat(
        "training data: inputs ", data.inputs.rows(), "x", n, " and targets ",
        data.targets.rows(), "x", data.targets.cols(), " do not fit a network ",
        net->input_dim(), " -> ", net->output_dim()));
  }
  if (!data.groups.empty() && static_cast<Eigen::Index>(data.groups.size()) != n) {
    return absl::InvalidArgumentError(absl::StrCat("training data: ", data.groups.size(),
                                                   " group ids for ", n, " samples"));
  }
  if (!data.inputs.allFinite() || !data.targets.allFinite()) {
    return absl::InvalidArgumentError("training data: non-finite values");
  }
  if (options.output_weights.size() > 0 && options.output_weights.size() != net->output_dim()) {
    return absl::InvalidArgumentError(absl::StrCat("trainer options: output_weights has size ",
                                                   options.output_weights.size(), ", the net ",
                                                   net->output_dim(), " outputs"));
  }

  // Split (by group when given).
  std::mt19937_64 rng(options.seed);
  std::vector<int> train_idx, val_idx;
  if (data.groups.empty()) {
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    const int n_val = static_cast<int>(std::round(options.validation_fraction * n));
    val_idx.assign(order.begin(), order.begin() + n_val);
    train_idx.assign(order.begin() + n_val, order.end());
  } else {
    std::vector<int> ids = data.groups;
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::shuffle(ids.begin(), ids.end(), rng);
    const int n_val = static_cast<int>(std::round(options.validation_fraction * ids.size()));
    std::unordered_map<int, bool> is_val;
    for (size_t k = 0; k < ids.size(); ++k) is_val[ids[k]] = static_cast<int>(k) < n_val;
    for (Eigen::Index i = 0; i < n; ++i) {
      (is_val[data.groups[i]] ? val_idx : train_idx).push_back(static_cast<int>(i));
    }
  }
  if (train_idx.empty() || val_idx.empty()) {
    return absl::InvalidArgumentError(
        absl::StrCat("training data: ", n, " samples leave an empty training (",
                     train_idx.size(), ") or validation (", val_idx.size(), ") split"));
  }
  Eigen::MatrixXd x_train = Gather(data.inputs, train_idx);
  Eigen::MatrixXd y_train = Gather(data.targets, train_idx);
  Eigen::MatrixXd x_val = Gather(data.inputs, val_idx);
  Eigen::MatrixXd y_val = Gather(data.targets, val_idx);
  if (options.fit_normalization) {
    const Eigen::VectorXd in_mean = x_train.rowwise().mean();
    const Eigen::VectorXd out_mean = y_train.rowwise().mean();
    if (absl::Status s = net->SetNormalization(in_mean, Std(x_train, in_mean), out_mean,
                                               Std(y_train, out_mean));
        !s.ok()) {
      return s;
    }
  }
  const auto normalise = [](Eigen::MatrixXd* m, const Eigen::VectorXd& mean,
                            const Eigen::VectorXd& std) {
    *m = (m->colwise() - mean).array().colwise() / std.array();
  };
  normalise(&x_train, net->input_mean(), net->input_std());
  normalise(&x_val, net->input_mean(), net->input_std());
  normalise(&y_train, net->output_mean(), net->output_std());
  normalise(&y_val, net->output_mean(), net->output_std());
  const Eigen::VectorXd w = options.output_weights.size() == 0
                                ? Eigen::VectorXd::Ones(net->output_dim())
                                : options.output_weights;

  const int n_train = static_cast<int>(train_idx.size());
  const int batch = std::min(options.batch_size, n_train);
  const int chunks = options.num_chunks;
  const int chunk_cap = (batch + chunks - 1) / chunks;
  // Validation in fixed blocks, summed in block order.
  const int n_val = static_cast<int>(val_idx.size());
  const int val_block = std::max(chunk_cap, 256);
  const int val_blocks = (n_val + val_block - 1) / val_block;

  const int threads = std::min(options.num_threads, chunks);
  ThreadPool pool(threads);
  std::vector<ChunkWorkspace> workspaces;
  workspaces.reserve(chunks);
  for (int c = 0; c < chunks; ++c) workspaces.emplace_back(*net, std::max(chunk_cap, val_block));
  std::vector<double> block_loss(std::max(chunks, val_blocks));

  std::vector<MlpLayer>& layers = net->mutable_layers();
  std::vector<MlpLayer> m1 = layers, m2 = layers, grad = layers;
  for (size_t l = 0; l < layers.size(); ++l) {
    m1[l].weight.setZero();
    m1[l].bias.setZero();
    m2[l] = m1[l];
  }
  Eigen::MatrixXd xb(net->input_dim(), batch), yb(net->output_dim(), batch);

  const auto validation_loss = [&] {
    const double scale = 1.0 / (static_cast<double>(n_val) * net->output_dim());
    pool.Run(val_blocks, [&](int b) {
      const int lo = b * val_block, len = std::min(val_block, n_val - lo);
      // Block b runs on pool thread b % threads: that thread's workspace.
      block_loss[b] = ChunkLossAndGradient(*net, x_val.middleCols(lo, len),
                                           y_val.middleCols(lo, len), w, scale, false,
                                           &workspaces[b % threads]);
    });
    double total = 0.0;
    for (int b = 0; b < val_blocks; ++b) total += block_loss[b];
    return total;
  };

  TrainingSummary summary;
  summary.train_samples = n_train;
  summary.validation_samples = n_val;
  summary.best_validation_loss = std::numeric_limits<double>::infinity();
  std::vector<MlpLayer> best = layers;
  std::vector<int> order(n_train);
  std::iota(order.begin(), order.end(), 0);
  long step = 0;
  int since_best = 0;
  summary.stop_reason = "max_epochs";
  for (int epoch = 0; epoch < options.max_epochs; ++epoch) {
    const double lr = std::max(options.min_learning_rate,
                               options.learning_rate *
                                   std::pow(options.learning_rate_decay, epoch));
    std::shuffle(order.begin(), order.end(), rng);
    double epoch_loss = 0.0;
    int batches = 0;
    for (int lo = 0; lo < n_train; lo += batch) {
      const int len = std::min(batch, n_train - lo);
      for (int k = 0; k < len; ++k) {
        xb.col(k) = x_train.col(order[lo + k]);
        yb.col(k) = y_train.col(order[lo + k]);
      }
      const double scale = 1.0 / (static_cast<double>(len) * net->output_dim());
      pool.Run(chunks, [&](int c) {
        const int c_lo = static_cast<int>(static_cast<long>(len) * c / chunks);
        const int c_hi = static_cast<int>(static_cast<long>(len) * (c + 1) / chunks);
        block_loss[c] = ChunkLossAndGradient(*net, xb.middleCols(c_lo, c_hi - c_lo),
                                             yb.middleCols(c_lo, c_hi - c_lo), w, scale,
                                             true, &workspaces[c]);
      });
      double loss = 0.0;
      for (int c = 0; c < chunks; ++c) loss += block_loss[c];
      ++step;
      const double bias1 = 1.0 - std::pow(options.beta1, static_cast<double>(step));
      const double bias2 = 1.0 - std::pow(options.beta2, static_cast<double>(step));
      const double step_size = lr * std::sqrt(bias2) / bias1;
      const double eps = options.epsilon * std::sqrt(bias2);
      for (size_t l = 0; l < layers.size(); ++l) {
        grad[l].weight = workspaces[0].grad[l].weight;
        grad[l].bias = workspaces[0].grad[l].bias;
        for (int c = 1; c < chunks; ++c) {
          grad[l].weight += workspaces[c].grad[l].weight;
          grad[l].bias += workspaces[c].grad[l].bias;
        }
        const auto adam = [&](auto& param, auto& m, auto& v, const auto& g) {
          m = options.beta1 * m + (1.0 - options.beta1) * g;
          v = options.beta2 * v + (1.0 - options.beta2) * g.cwiseAbs2();
          param.array() -= step_size * m.array() / (v.array().sqrt() + eps);
        };
        adam(layers[l].weight, m1[l].weight, m2[l].weight, grad[l].weight);
        adam(layers[l].bias, m1[l].bias, m2[l].bias, grad[l].bias);
      }
      epoch_loss += loss;
      ++batches;
    }
    const double val = validation_loss();
    if (!std::isfinite(val)) {
      return absl::InternalError(
          absl::StrCat("training diverged at epoch ", epoch, " (validation loss ", val,
                       "); lower the learning rate"));
    }
    EpochReport report;
    report.epoch = epoch;
    report.max_epochs = options.max_epochs;
    report.train_loss = epoch_loss / batches;
    report.validation_loss = val;
    report.learning_rate = lr;
    report.improved = val < summary.best_validation_loss;
    if (report.improved) {
      summary.best_validation_loss = val;
      summary.best_epoch = epoch;
      best = layers;
      since_best = 0;
    } else {
      ++since_best;
    }
    report.best_validation_loss = summary.best_validation_loss;
    report.elapsed_s = elapsed();
    report.eta_s = report.elapsed_s / (epoch + 1) * (options.max_epochs - epoch - 1);
    summary.epochs = epoch + 1;
    summary.final_train_loss = report.train_loss;
    if (progress) progress(report);
    if (since_best >= options.patience) {
      summary.stop_reason = "patience";
      break;
    }
    if (report.elapsed_s >= options.time_limit_s) {
      summary.stop_reason = "time_limit";
      break;
    }
  }
  layers = best;
  summary.wall_s = elapsed();
  return summary;
}

}  // namespace kinoplan
