#include "learning/mlp.h"

#include <algorithm>
#include <cmath>

#include "absl/strings/str_cat.h"
#include "base/check.h"

namespace kinoplan {

const char* ActivationName(Activation a) {
  switch (a) {
    case Activation::kIdentity:
      return "identity";
    case Activation::kTanh:
      return "tanh";
    case Activation::kRelu:
      return "relu";
  }
  return "unknown";
}

void ApplyActivation(Activation activation, Eigen::Ref<Eigen::MatrixXd> z) {
  switch (activation) {
    case Activation::kIdentity:
      return;
    case Activation::kTanh:
      // tanh z = 1 - 2 / (exp(2z) + 1): Eigen vectorises exp for doubles but
      // not tanh (3-4x faster here; absolute error ~1e-16; saturates to +-1).
      z = 1.0 - 2.0 / ((2.0 * z.array()).exp() + 1.0);
      return;
    case Activation::kRelu:
      z = z.cwiseMax(0.0);
      return;
  }
}

Mlp Mlp::Create(const std::vector<int>& sizes, Activation hidden, std::mt19937_64* rng) {
  KINOPLAN_CHECK(sizes.size() >= 2) << "an MLP needs an input and an output size";
  KINOPLAN_CHECK(rng != nullptr);
  for (int n : sizes) KINOPLAN_CHECK(n > 0) << "layer size " << n;
  Mlp net;
  const double gain = hidden == Activation::kRelu ? 2.0 : 1.0;
  std::normal_distribution<double> normal(0.0, 1.0);
  for (size_t l = 1; l < sizes.size(); ++l) {
    MlpLayer layer;
    layer.weight.resize(sizes[l], sizes[l - 1]);
    const double scale = std::sqrt(gain / sizes[l - 1]);
    for (Eigen::Index j = 0; j < layer.weight.cols(); ++j) {
      for (Eigen::Index i = 0; i < layer.weight.rows(); ++i) {
        layer.weight(i, j) = scale * normal(*rng);
      }
    }
    layer.bias = Eigen::VectorXd::Zero(sizes[l]);
    layer.activation = l + 1 == sizes.size() ? Activation::kIdentity : hidden;
    net.layers_.push_back(std::move(layer));
  }
  net.input_mean_ = Eigen::VectorXd::Zero(sizes.front());
  net.input_std_ = Eigen::VectorXd::Ones(sizes.front());
  net.output_mean_ = Eigen::VectorXd::Zero(sizes.back());
  net.output_std_ = Eigen::VectorXd::Ones(sizes.back());
  return net;
}

int Mlp::max_width() const {
  int w = input_dim();
  for (const MlpLayer& layer : layers_) w = std::max<int>(w, layer.weight.rows());
  return w;
}

int Mlp::num_parameters() const {
  int n = 0;
  for (const MlpLayer& layer : layers_) n += layer.weight.size() + layer.bias.size();
  return n;
}

std::vector<int> Mlp::sizes() const {
  std::vector<int> s;
  if (layers_.empty()) return s;
  s.push_back(layers_.front().weight.cols());
  for (const MlpLayer& layer : layers_) s.push_back(layer.weight.rows());
  return s;
}

long Mlp::multiply_adds() const {
  long n = 0;
  for (const MlpLayer& layer : layers_) n += layer.weight.size();
  return n;
}

absl::Status Mlp::SetNormalization(const Eigen::VectorXd& input_mean,
                                   const Eigen::VectorXd& input_std,
                                   const Eigen::VectorXd& output_mean,
                                   const Eigen::VectorXd& output_std) {
  if (input_mean.size() != input_dim() || input_std.size() != input_dim()) {
    return absl::InvalidArgumentError(absl::StrCat("mlp: input normalisation has size ",
                                                   input_mean.size(), "/", input_std.size(),
                                                   ", the network takes ", input_dim()));
  }
  if (output_mean.size() != output_dim() || output_std.size() != output_dim()) {
    return absl::InvalidArgumentError(absl::StrCat(
        "mlp: output normalisation has size ", output_mean.size(), "/", output_std.size(),
        ", the network gives ", output_dim()));
  }
  const auto bad_std = [](const Eigen::VectorXd& s) {
    return !s.allFinite() || (s.array() <= 0.0).any();
  };
  if (!input_mean.allFinite() || !output_mean.allFinite() || bad_std(input_std) ||
      bad_std(output_std)) {
    return absl::InvalidArgumentError(
        "mlp: normalisation means must be finite and stds finite and > 0");
  }
  input_mean_ = input_mean;
  input_std_ = input_std;
  output_mean_ = output_mean;
  output_std_ = output_std;
  return absl::OkStatus();
}

absl::Status Mlp::Validate() const {
  if (layers_.empty()) return absl::InvalidArgumentError("mlp: no layers");
  Eigen::Index width = input_mean_.size();
  if (width == 0) return absl::InvalidArgumentError("mlp: input size 0");
  for (size_t l = 0; l < layers_.size(); ++l) {
    const MlpLayer& layer = layers_[l];
    if (layer.weight.cols() != width || layer.weight.rows() == 0 ||
        layer.bias.size() != layer.weight.rows()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "mlp: layer ", l, " has weight ", layer.weight.rows(), "x", layer.weight.cols(),
          " and bias ", layer.bias.size(), " after a layer of width ", width));
    }
    if (!layer.weight.allFinite() || !layer.bias.allFinite()) {
      return absl::InvalidArgumentError(absl::StrCat("mlp: layer ", l, " is not finite"));
    }
    const int a = static_cast<int>(layer.activation);
    if (a < 0 || a > 2) {
      return absl::InvalidArgumentError(absl::StrCat("mlp: layer ", l, " activation ", a));
    }
    width = layer.weight.rows();
  }
  if (layers_.back().activation != Activation::kIdentity) {
    return absl::InvalidArgumentError("mlp: the output layer must be linear (identity)");
  }
  if (input_std_.size() != input_mean_.size() || output_mean_.size() != width ||
      output_std_.size() != width) {
    return absl::InvalidArgumentError("mlp: normalisation sizes do not match the layers");
  }
  if (!input_mean_.allFinite() || !output_mean_.allFinite() || !input_std_.allFinite() ||
      !output_std_.allFinite() || (input_std_.array() <= 0).any() ||
      (output_std_.array() <= 0).any()) {
    return absl::InvalidArgumentError("mlp: normalisation is not finite or has std <= 0");
  }
  return absl::OkStatus();
}

void Mlp::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& x, MlpWorkspace* ws,
                   Eigen::Ref<Eigen::VectorXd> y) const {
  KINOPLAN_CHECK(ws != nullptr && ws->a_.size() >= max_width()) << "workspace too small";
  KINOPLAN_CHECK(x.size() == input_dim() && y.size() == output_dim());
  Eigen::VectorXd* in = &ws->a_;
  Eigen::VectorXd* out = &ws->b_;
  in->head(input_dim()) = (x - input_mean_).cwiseQuotient(input_std_);
  Eigen::Index width = input_dim();
  for (const MlpLayer& layer : layers_) {
    const Eigen::Index n = layer.weight.rows();
    auto z = out->head(n);
    z.noalias() = layer.weight * in->head(width);
    z += layer.bias;
    ApplyActivation(layer.activation, z);
    std::swap(in, out);
    width = n;
  }
  y = output_mean_ + output_std_.cwiseProduct(in->head(width));
}

void Mlp::EvaluateBatch(const Eigen::Ref<const Eigen::MatrixXd>& X, MlpBatchWorkspace* ws,
                        Eigen::Ref<Eigen::MatrixXd> Y) const {
  KINOPLAN_CHECK(ws != nullptr && ws->a_.rows() >= max_width()) << "workspace too small";
  KINOPLAN_CHECK(X.rows() == input_dim() && Y.rows() == output_dim() && Y.cols() == X.cols());
  KINOPLAN_CHECK(X.cols() <= ws->capacity())
      << X.cols() << " inputs, workspace capacity " << ws->capacity();
  const Eigen::Index cols = X.cols();
  Eigen::MatrixXd* in = &ws->a_;
  Eigen::MatrixXd* out = &ws->b_;
  in->topLeftCorner(input_dim(), cols) =
      (X.colwise() - input_mean_).array().colwise() / input_std_.array();
  Eigen::Index width = input_dim();
  for (const MlpLayer& layer : layers_) {
    const Eigen::Index n = layer.weight.rows();
    auto z = out->topLeftCorner(n, cols);
    z.noalias() = layer.weight * in->topLeftCorner(width, cols);
    z.colwise() += layer.bias;
    ApplyActivation(layer.activation, z);
    std::swap(in, out);
    width = n;
  }
  Y = (in->topLeftCorner(width, cols).array().colwise() * output_std_.array()).matrix();
  Y.colwise() += output_mean_;
}

void Mlp::EvaluateWithJacobian(const Eigen::Ref<const Eigen::VectorXd>& x, MlpWorkspace* ws,
                               Eigen::Ref<Eigen::VectorXd> y,
                               Eigen::Ref<Eigen::MatrixXd> J) const {
  KINOPLAN_CHECK(ws != nullptr && ws->a_.size() >= max_width()) << "workspace too small";
  KINOPLAN_CHECK(x.size() == input_dim() && y.size() == output_dim());
  KINOPLAN_CHECK(J.rows() == output_dim() && J.cols() == input_dim());
  const Eigen::Index d = input_dim();
  Eigen::VectorXd* in = &ws->a_;
  Eigen::VectorXd* out = &ws->b_;
  Eigen::MatrixXd* jin = &ws->jac_a_;
  Eigen::MatrixXd* jout = &ws->jac_b_;
  in->head(d) = (x - input_mean_).cwiseQuotient(input_std_);
  jin->topRows(d).setZero();
  jin->topRows(d).diagonal() = input_std_.cwiseInverse();
  Eigen::Index width = d;
  for (const MlpLayer& layer : layers_) {
    const Eigen::Index n = layer.weight.rows();
    auto z = out->head(n);
    z.noalias() = layer.weight * in->head(width);
    z += layer.bias;
    auto jz = jout->topRows(n);
    jz.noalias() = layer.weight * jin->topRows(width);
    switch (layer.activation) {
      case Activation::kIdentity:
        break;
      case Activation::kTanh:
        ApplyActivation(Activation::kTanh, z);
        jz = (1.0 - z.array().square()).matrix().asDiagonal() * jz;
        break;
      case Activation::kRelu:
        for (Eigen::Index i = 0; i < n; ++i) {
          if (z[i] <= 0.0) {
            z[i] = 0.0;
            jz.row(i).setZero();
          }
        }
        break;
    }
    std::swap(in, out);
    std::swap(jin, jout);
    width = n;
  }
  y = output_mean_ + output_std_.cwiseProduct(in->head(width));
  J = output_std_.asDiagonal() * jin->topRows(width);
}

bool Mlp::operator==(const Mlp& other) const {
  if (layers_.size() != other.layers_.size()) return false;
  const auto same = [](const auto& a, const auto& b) {
    return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
  };
  for (size_t l = 0; l < layers_.size(); ++l) {
    const MlpLayer& a = layers_[l];
    const MlpLayer& b = other.layers_[l];
    if (a.activation != b.activation || !same(a.weight, b.weight) || !same(a.bias, b.bias)) {
      return false;
    }
  }
  return same(input_mean_, other.input_mean_) && same(input_std_, other.input_std_) &&
         same(output_mean_, other.output_mean_) && same(output_std_, other.output_std_);
}

MlpWorkspace::MlpWorkspace(const Mlp& net)
    : a_(net.max_width()),
      b_(net.max_width()),
      jac_a_(net.max_width(), net.input_dim()),
      jac_b_(net.max_width(), net.input_dim()) {}

MlpBatchWorkspace::MlpBatchWorkspace(const Mlp& net, int capacity)
    : a_(net.max_width(), capacity), b_(net.max_width(), capacity) {
  KINOPLAN_CHECK(capacity > 0);
}

}  // namespace kinoplan
