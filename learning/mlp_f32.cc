#include "learning/mlp_f32.h"

#include <algorithm>
#include <utility>

#include "base/check.h"

#if defined(__x86_64__) || defined(__i386__)
#define KINOPLAN_MLP_F32_X86 1
#else
#define KINOPLAN_MLP_F32_X86 0
#endif

// Every helper of the kernel body is always_inline, so that it is compiled
// with the instruction set of the entry point it is inlined into.
#define KINOPLAN_F32_INLINE inline __attribute__((always_inline))

// The kernels' vectors are passed by value between always_inline helpers
// only (no ABI boundary); GCC's note on the 32-byte vector ABI is moot.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace kinoplan {
namespace {

// The kernels' vectors, may_alias: MlpF32Block storage (16 floats) is read
// and written through them. The AVX-512 kernel uses 16-float vectors, one
// per block; the AVX2 kernel 8-float vectors, two per block; the portable
// one 4-float vectors, four per block (the baseline x86-64 ISA, SSE2, has
// 4-float registers: GCC lowers compares and min/max of wider vectors there
// to scalar code).
typedef float Vec16 __attribute__((vector_size(64), may_alias, aligned(64)));
typedef float Vec8 __attribute__((vector_size(32), may_alias, aligned(32)));
typedef float Vec4 __attribute__((vector_size(16), may_alias, aligned(16)));
constexpr int kLanes = 16;  // floats per MlpF32Block
static_assert(sizeof(MlpF32Block) == kLanes * sizeof(float), "MlpF32Block is 16 floats");

template <class V>
KINOPLAN_F32_INLINE V Splat(float x) {
  return V{} + x;
}

// Eigen's generic_fast_tanh_float (Eigen/src/Core/MathFunctionsImpl.h,
// MPL2): p(x) / q(x), clamped to the range where it stays below 1 in float
// arithmetic without FMA (the clamp Eigen uses when it has no FMA; also safe
// with FMA); |x| < 4e-4 returns x.
template <class V>
KINOPLAN_F32_INLINE V Tanh(const V& a) {
  const V c = Splat<V>(7.90531110763549805f);
  V x = a > c ? c : a;
  x = x < -c ? -c : x;
  const V abs_a = a < Splat<V>(0.0f) ? -a : a;
  const V x2 = x * x;
  V p = x2 * Splat<V>(-2.76076847742355e-16f) + Splat<V>(2.00018790482477e-13f);
  p = x2 * p + Splat<V>(-8.60467152213735e-11f);
  p = x2 * p + Splat<V>(5.12229709037114e-08f);
  p = x2 * p + Splat<V>(1.48572235717979e-05f);
  p = x2 * p + Splat<V>(6.37261928875436e-04f);
  p = x2 * p + Splat<V>(4.89352455891786e-03f);
  p = x * p;
  V q = x2 * Splat<V>(1.19825839466702e-06f) + Splat<V>(1.18534705686654e-04f);
  q = x2 * q + Splat<V>(2.26843463243900e-03f);
  q = x2 * q + Splat<V>(4.89352518554385e-03f);
  const V r = p / q;
  return abs_a < Splat<V>(4e-4f) ? a : r;
}

template <class V>
KINOPLAN_F32_INLINE V Relu(const V& a) {
  return a > Splat<V>(0.0f) ? a : Splat<V>(0.0f);
}

// A layer seen as vectors V: `vecs` of them per input (its stride), of
// which the first `count` hold outputs; the weights and the bias.
template <class V>
struct LayerView {
  static constexpr int kVecLanes = static_cast<int>(sizeof(V) / sizeof(float));
  explicit LayerView(const MlpF32::Layer& layer)
      : vecs(layer.vecs_out * (kLanes / kVecLanes)),
        count((layer.n_out + kVecLanes - 1) / kVecLanes),
        n_in(layer.n_in),
        activation(layer.activation),
        weight(reinterpret_cast<const V*>(layer.weight.data())),
        bias(reinterpret_cast<const V*>(layer.bias.data())) {}
  int vecs, count, n_in;
  Activation activation;
  const V* weight;
  const V* bias;
};

// out[v0 .. v0 + B) = sigma(bias + W x) for B vectors of outputs: B
// independent accumulator chains (B = 8 covers FMA latency x throughput).
template <class V>
KINOPLAN_F32_INLINE V Activate(Activation activation, const V& z) {
  if (activation == Activation::kTanh) return Tanh<V>(z);
  if (activation == Activation::kRelu) return Relu<V>(z);
  return z;
}

// (vector * scalar broadcasts the scalar: one load-and-broadcast per input;
// Splat's 0 + x would add a scalar addition that cannot fold, 0 + -0 being
// +0.)
// B vectors of outputs from v0 on. kSplit = 1: one chain per vector,
// acc = bias + sum_j w_j x_j in order j = 0, 1, ... (B = 8 chains cover
// FMA latency x throughput). kSplit = 2: two chains per vector, the even
// and the odd inputs, added at the end (bias + even) + odd: 2 B chains for
// a layer with only B vectors of outputs (a 64-wide layer is 4 vectors of
// 16 floats).
template <class V, int B, int kSplit>
KINOPLAN_F32_INLINE void Block(const LayerView<V>& layer, int v0, const float* x, V* out) {
  static_assert(kSplit == 1 || kSplit == 2, "kSplit is 1 or 2");
  const V* w = layer.weight + v0;
  V acc[B], odd[B];
#pragma GCC unroll 8
  for (int b = 0; b < B; ++b) {
    acc[b] = layer.bias[v0 + b];
    odd[b] = Splat<V>(0.0f);
  }
  int j = 0;
  if (kSplit == 2) {
    for (; j + 2 <= layer.n_in; j += 2, w += 2 * layer.vecs) {
      const float x0 = x[j], x1 = x[j + 1];
#pragma GCC unroll 8
      for (int b = 0; b < B; ++b) {
        acc[b] += w[b] * x0;
        odd[b] += w[layer.vecs + b] * x1;
      }
    }
  }
  for (; j < layer.n_in; ++j, w += layer.vecs) {
    const float xj = x[j];
#pragma GCC unroll 8
    for (int b = 0; b < B; ++b) acc[b] += w[b] * xj;
  }
#pragma GCC unroll 8
  for (int b = 0; b < B; ++b) {
    out[v0 + b] = Activate<V>(layer.activation, kSplit == 2 ? acc[b] + odd[b] : acc[b]);
  }
}

// One vector of outputs, the inputs split over kChains chains (a narrow
// output layer would otherwise be one chain of n_in dependent FMAs), added
// pairwise at the end.
template <class V, int kChains>
KINOPLAN_F32_INLINE void Single(const LayerView<V>& layer, int v, const float* x, V* out) {
  static_assert(kChains == 4 || kChains == 8, "kChains is 4 or 8");
  const int vecs = layer.vecs;
  const V* w = layer.weight + v;
  V acc[kChains];
  acc[0] = layer.bias[v];
#pragma GCC unroll 8
  for (int c = 1; c < kChains; ++c) acc[c] = Splat<V>(0.0f);
  int j = 0;
  for (; j + kChains <= layer.n_in; j += kChains, w += kChains * vecs) {
#pragma GCC unroll 8
    for (int c = 0; c < kChains; ++c) acc[c] += w[c * vecs] * x[j + c];
  }
  for (; j < layer.n_in; ++j, w += vecs) acc[0] += w[0] * x[j];
  V sum = (acc[0] + acc[1]) + (acc[2] + acc[3]);
  if (kChains == 8) sum = sum + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
  out[v] = Activate<V>(layer.activation, sum);
}

// The forward pass on vectors V, kBlock of them per pass over the inputs.
// The portable and AVX2 kernels (kBlock = 8, kSplit = 1, kChains = 4: 8
// accumulators, half the 16 registers of both ISAs) add the same products
// in the same order and differ only in FMA rounding. The AVX-512 kernel
// (kBlock = 4, kSplit = 2, kChains = 8) adds them in another order: the
// same function to float rounding (mlp_f32_test).
template <class V, int kBlock, int kSplit, int kChains>
KINOPLAN_F32_INLINE void ForwardBody(const std::vector<MlpF32::Layer>& layers,
                                     MlpF32Block* a, MlpF32Block* b, const float** result) {
  V* in = reinterpret_cast<V*>(a);
  V* out = reinterpret_cast<V*>(b);
  for (const MlpF32::Layer& l : layers) {
    const LayerView<V> layer(l);
    const float* x = reinterpret_cast<const float*>(in);
    int v = 0;
    for (; v + kBlock <= layer.count; v += kBlock) Block<V, kBlock, kSplit>(layer, v, x, out);
    for (; v < layer.count; ++v) Single<V, kChains>(layer, v, x, out);
    std::swap(in, out);
  }
  *result = reinterpret_cast<const float*>(in);
}

void ForwardPortable(const std::vector<MlpF32::Layer>& layers, MlpF32Block* a,
                     MlpF32Block* b, const float** result) {
  ForwardBody<Vec4, 8, 1, 4>(layers, a, b, result);
}

#if KINOPLAN_MLP_F32_X86
__attribute__((target("avx2,fma"))) void ForwardAvx2Fma(
    const std::vector<MlpF32::Layer>& layers, MlpF32Block* a, MlpF32Block* b,
    const float** result) {
  ForwardBody<Vec8, 8, 1, 4>(layers, a, b, result);
}

__attribute__((target("avx512f"))) void ForwardAvx512(
    const std::vector<MlpF32::Layer>& layers, MlpF32Block* a, MlpF32Block* b,
    const float** result) {
  ForwardBody<Vec16, 4, 2, 8>(layers, a, b, result);
}
#endif

}  // namespace

const char* MlpKernelName(MlpKernel kernel) {
  switch (kernel) {
    case MlpKernel::kAuto:
      return "auto";
    case MlpKernel::kPortable:
      return "portable";
    case MlpKernel::kAvx2Fma:
      return "avx2_fma";
    case MlpKernel::kAvx512:
      return "avx512";
  }
  return "unknown";
}

bool CpuHasAvx2Fma() {
#if KINOPLAN_MLP_F32_X86
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

bool CpuHasAvx512() {
#if KINOPLAN_MLP_F32_X86
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f");
#else
  return false;
#endif
}

MlpKernel BestMlpKernel() {
  if (CpuHasAvx512()) return MlpKernel::kAvx512;
  if (CpuHasAvx2Fma()) return MlpKernel::kAvx2Fma;
  return MlpKernel::kPortable;
}

bool CpuSupports(MlpKernel kernel) {
  switch (kernel) {
    case MlpKernel::kAuto:
    case MlpKernel::kPortable:
      return true;
    case MlpKernel::kAvx2Fma:
      return CpuHasAvx2Fma();
    case MlpKernel::kAvx512:
      return CpuHasAvx512();
  }
  return false;
}

MlpF32::MlpF32(const Mlp& net, MlpKernel kernel) {
  KINOPLAN_CHECK(net.Validate().ok()) << net.Validate().message();
  if (kernel == MlpKernel::kAuto) kernel = BestMlpKernel();
  KINOPLAN_CHECK(CpuSupports(kernel))
      << "the " << MlpKernelName(kernel) << " kernel needs a CPU with its instructions";
  kernel_ = kernel;
  forward_ = &ForwardPortable;
#if KINOPLAN_MLP_F32_X86
  if (kernel == MlpKernel::kAvx2Fma) forward_ = &ForwardAvx2Fma;
  if (kernel == MlpKernel::kAvx512) forward_ = &ForwardAvx512;
#endif
  const auto vecs = [](Eigen::Index n) { return static_cast<int>((n + kLanes - 1) / kLanes); };
  max_vecs_ = vecs(net.input_dim());
  for (const MlpLayer& l : net.layers()) {
    Layer layer;
    layer.n_in = static_cast<int>(l.weight.cols());
    layer.n_out = static_cast<int>(l.weight.rows());
    layer.vecs_out = vecs(l.weight.rows());
    layer.activation = l.activation;
    layer.weight.assign(static_cast<size_t>(layer.n_in) * layer.vecs_out, MlpF32Block{});
    layer.bias.assign(layer.vecs_out, MlpF32Block{});
    for (Eigen::Index i = 0; i < l.weight.rows(); ++i) {
      layer.bias[i / kLanes].f[i % kLanes] = static_cast<float>(l.bias[i]);
      for (int j = 0; j < layer.n_in; ++j) {
        layer.weight[j * layer.vecs_out + i / kLanes].f[i % kLanes] =
            static_cast<float>(l.weight(i, j));
      }
    }
    max_vecs_ = std::max(max_vecs_, layer.vecs_out);
    layers_.push_back(std::move(layer));
  }
  input_mean_ = net.input_mean();
  input_scale_ = net.input_std().cwiseInverse();
  output_mean_ = net.output_mean();
  output_std_ = net.output_std();
}

void MlpF32::Evaluate(const double* x, MlpF32Workspace* ws, double* y) const {
  KINOPLAN_CHECK(forward_ != nullptr) << "MlpF32 not built from a network";
  KINOPLAN_CHECK(ws != nullptr && static_cast<int>(ws->a_.size()) >= max_vecs_ &&
                 static_cast<int>(ws->b_.size()) >= max_vecs_)
      << "workspace too small";
  float* in = ws->a_.data()->f;
  for (int i = 0; i < input_dim(); ++i) {
    in[i] = static_cast<float>((x[i] - input_mean_[i]) * input_scale_[i]);
  }
  const float* out = nullptr;
  forward_(layers_, ws->a_.data(), ws->b_.data(), &out);
  for (int i = 0; i < output_dim(); ++i) {
    y[i] = output_mean_[i] + output_std_[i] * static_cast<double>(out[i]);
  }
}

void MlpF32::EvaluateBatch(const Eigen::Ref<const Eigen::MatrixXd>& X, MlpF32Workspace* ws,
                           Eigen::Ref<Eigen::MatrixXd> Y) const {
  KINOPLAN_CHECK(X.rows() == input_dim() && Y.rows() == output_dim() && Y.cols() == X.cols());
  // One input at a time: a 64-wide layer's weights (16 KB) stay in L1 and
  // each matrix-vector product already runs 8 independent FMA chains, so
  // blocking columns gains nothing at these sizes (learning/mlp_benchmark).
  for (Eigen::Index i = 0; i < X.cols(); ++i) Evaluate(X.col(i).data(), ws, Y.col(i).data());
}

MlpF32Workspace::MlpF32Workspace(const MlpF32& net)
    : a_(std::max(1, net.max_vecs())), b_(std::max(1, net.max_vecs())) {}

}  // namespace kinoplan
