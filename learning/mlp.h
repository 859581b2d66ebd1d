// A small multilayer perceptron on Eigen, for fast evaluation in hot loops.
//
//   std::mt19937_64 rng(7);
//   Mlp net = Mlp::Create({6, 64, 64, 2}, Activation::kTanh, &rng);
//   MlpWorkspace ws(net);                  // per thread; reused, never reallocates
//   Eigen::VectorXd x(6), y(2);
//   net.Evaluate(x, &ws, y);               // y = f(x), physical units
//   MlpBatchWorkspace bws(net, 32);        // up to 32 inputs per call
//   net.EvaluateBatch(X, &bws, Y);         // columns of X (6 x n) -> columns of Y (2 x n)
//
// The maths. Layer l (l = 1..L) maps a_{l-1} (n_{l-1}) to
//   a_l = sigma_l(W_l a_{l-1} + b_l),  W_l: n_l x n_{l-1},
// with sigma_l = the hidden activation (tanh or ReLU) for l < L and the
// identity for the output layer. The network sees normalised inputs and
// produces normalised outputs:
//   a_0 = (x - input_mean) ./ input_std,   y = output_mean + output_std .* a_L.
// The normalisation is part of the model (it is stored with the weights), so
// a loaded model is used on raw inputs.
//
// Model / workspace split (as Crocoddyl's model / data): an Mlp is immutable
// while evaluated and may be shared by threads; each thread owns its
// workspaces, whose buffers are sized once, so Evaluate and EvaluateBatch
// (up to the workspace's capacity) do not allocate. Everything is float64.
#ifndef KINOPLAN_LEARNING_MLP_H_
#define KINOPLAN_LEARNING_MLP_H_

#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "absl/status/status.h"

namespace kinoplan {

enum class Activation : int { kIdentity = 0, kTanh = 1, kRelu = 2 };

// "identity", "tanh", "relu".
const char* ActivationName(Activation a);

struct MlpLayer {
  Eigen::MatrixXd weight;  // n_out x n_in
  Eigen::VectorXd bias;    // n_out
  Activation activation = Activation::kIdentity;
};

class Mlp {
 public:
  Mlp() = default;

  // sizes = {n_0, n_1, ..., n_L} (L >= 1 layers, every n > 0); hidden layers
  // use `hidden`, the output layer the identity. Weights are drawn from
  // N(0, gain / n_in) (gain 1 for tanh, Xavier/LeCun; 2 for ReLU, He),
  // biases zero; normalisation is the identity (mean 0, std 1).
  static Mlp Create(const std::vector<int>& sizes, Activation hidden, std::mt19937_64* rng);

  int input_dim() const { return input_mean_.size(); }
  int output_dim() const { return output_mean_.size(); }
  int num_layers() const { return static_cast<int>(layers_.size()); }
  // The widest layer (input and output included): workspace buffer height.
  int max_width() const;
  // Number of weights and biases.
  int num_parameters() const;
  // {n_0, ..., n_L}.
  std::vector<int> sizes() const;
  // Multiply-adds of one forward pass (sum of n_l n_{l-1}); FLOPs = 2x this.
  long multiply_adds() const;

  const std::vector<MlpLayer>& layers() const { return layers_; }
  std::vector<MlpLayer>& mutable_layers() { return layers_; }

  const Eigen::VectorXd& input_mean() const { return input_mean_; }
  const Eigen::VectorXd& input_std() const { return input_std_; }
  const Eigen::VectorXd& output_mean() const { return output_mean_; }
  const Eigen::VectorXd& output_std() const { return output_std_; }
  // Sets the normalisation; InvalidArgument on a size mismatch or a std
  // that is not finite and > 0.
  absl::Status SetNormalization(const Eigen::VectorXd& input_mean,
                                const Eigen::VectorXd& input_std,
                                const Eigen::VectorXd& output_mean,
                                const Eigen::VectorXd& output_std);

  // OK when the layers chain (sizes match), the output layer is the
  // identity, and every number is finite; otherwise InvalidArgument naming
  // the layer and the field.
  absl::Status Validate() const;

  // y = f(x) for one input (x: input_dim, y: output_dim).
  void Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, class MlpWorkspace* ws,
                Eigen::Ref<Eigen::VectorXd> y) const;
  // Y.col(i) = f(X.col(i)) with one matrix product per layer; X has
  // input_dim rows and at most the workspace's capacity columns.
  void EvaluateBatch(const Eigen::Ref<const Eigen::MatrixXd>& X, class MlpBatchWorkspace* ws,
                     Eigen::Ref<Eigen::MatrixXd> Y) const;
  // y = f(x) and J = dy/dx (output_dim x input_dim), in physical units.
  void EvaluateWithJacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                            class MlpWorkspace* ws, Eigen::Ref<Eigen::VectorXd> y,
                            Eigen::Ref<Eigen::MatrixXd> J) const;

  // Bit-exact equality of shapes, activations, weights and normalisation.
  bool operator==(const Mlp& other) const;
  bool operator!=(const Mlp& other) const { return !(*this == other); }

 private:
  std::vector<MlpLayer> layers_;
  Eigen::VectorXd input_mean_, input_std_, output_mean_, output_std_;
};

// Scratch buffers for single-input evaluation of one network shape.
class MlpWorkspace {
 public:
  explicit MlpWorkspace(const Mlp& net);

 private:
  friend class Mlp;
  Eigen::VectorXd a_, b_;  // ping-pong activations, max_width each
  Eigen::MatrixXd jac_a_, jac_b_;  // d(activation)/d(input), max_width x input_dim
};

// Scratch buffers for batches of up to `capacity` inputs.
class MlpBatchWorkspace {
 public:
  MlpBatchWorkspace(const Mlp& net, int capacity);
  int capacity() const { return static_cast<int>(a_.cols()); }

 private:
  friend class Mlp;
  Eigen::MatrixXd a_, b_;  // max_width x capacity
};

// Applies sigma in place.
void ApplyActivation(Activation activation, Eigen::Ref<Eigen::MatrixXd> z);

}  // namespace kinoplan

#endif  // KINOPLAN_LEARNING_MLP_H_
