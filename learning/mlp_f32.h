// A float32 inference copy of an Mlp with runtime CPU dispatch: the fast
// path of the learned car steering's hot loops (controller rollouts, batched
// cost-to-go).
//
//   const Mlp& net = models.controller;          // float64: files, training
//   MlpF32 fast(net);                            // float32 copy, kernel chosen here
//   MlpF32Workspace ws(fast);                    // per thread
//   double x[3] = {...}, y[2];
//   fast.Evaluate(x, &ws, y);                    // y ~= net's y (see Accuracy)
//   fast.EvaluateBatch(X, &ws, Y);               // columns, any count
//
// ## What it computes
// The same function as Mlp::Evaluate (learning/mlp.h): the input
// normalisation and the output de-normalisation in float64, the layers in
// float32 (weights and biases rounded once, at construction; the model
// files and training stay float64). tanh is a rational approximation
// (Eigen's generic_fast_tanh_float: odd degree-13 over even degree-6
// polynomials, inputs clamped to +-7.9988, |error| <= a few float ulps).
//
// ## Kernels and dispatch
// One kernel body, written with GCC/clang vector extensions (8 floats per
// vector), compiled twice: for the build's baseline target (x86-64: SSE2,
// the portable default build) and with __attribute__((target("avx2,fma"))).
// The constructor picks the AVX2+FMA kernel when `kernel` is kAuto and the
// CPU has both (__builtin_cpu_supports, which also checks that the OS saves
// the YMM registers); the choice is stored in the object (no global state),
// so tests can run both on the same inputs. The AVX2 kernel rounds a*b+c
// once (FMA), the portable one twice: their outputs differ in the last float
// bits, so the car's plans may differ between CPUs with and without AVX2
// (within the tolerances measured below); on one CPU they are deterministic.
//
// ## Accuracy (deviation from float64 evaluation: what, why, measured effect)
// What: float32 layers instead of float64. Why: twice the lanes per vector
// and a vectorised tanh; the controller pass takes 0.30 us instead of 2.1 us
// in the default build. Effect: the outputs of the shipped models differ
// from Mlp::Evaluate by <= 2e-5 relative to the output's std (mlp_f32_test,
// 10,000 inputs over the training ranges); effects on rollouts, plans and
// eval_controller are stated in steering/learned_pff_steering.h.
#ifndef KINOPLAN_LEARNING_MLP_F32_H_
#define KINOPLAN_LEARNING_MLP_F32_H_

#include <vector>

#include <Eigen/Core>

#include "learning/mlp.h"

namespace kinoplan {

// Storage of 8 floats, 32-byte aligned (a GCC vector of 8 floats is only
// 16-byte aligned in a build without AVX); the kernels read and write it
// through a may_alias vector type.
struct alignas(32) MlpF32Block {
  float f[8];
};

enum class MlpKernel : int {
  kAuto = 0,      // AVX2 + FMA when the CPU has them, else portable
  kPortable = 1,  // the build's baseline instruction set
  kAvx2Fma = 2,   // refused (CHECK) on a CPU without AVX2 and FMA
};

// "auto", "portable", "avx2_fma".
const char* MlpKernelName(MlpKernel kernel);
// True when this CPU (and OS) can run the kAvx2Fma kernel.
bool CpuHasAvx2Fma();

class MlpF32 {
 public:
  MlpF32() = default;
  // `net` must be valid (Mlp::Validate); the copy does not refer to it.
  explicit MlpF32(const Mlp& net, MlpKernel kernel = MlpKernel::kAuto);

  int input_dim() const { return static_cast<int>(input_mean_.size()); }
  int output_dim() const { return static_cast<int>(output_mean_.size()); }
  // The kernel in use (never kAuto).
  MlpKernel kernel() const { return kernel_; }
  // Vectors per activation buffer (the widest layer).
  int max_vecs() const { return max_vecs_; }

  // y[0..output_dim) = f(x[0..input_dim)).
  void Evaluate(const double* x, class MlpF32Workspace* ws, double* y) const;
  // Y.col(i) = f(X.col(i)); X: input_dim rows, Y: output_dim rows, same cols.
  void EvaluateBatch(const Eigen::Ref<const Eigen::MatrixXd>& X, class MlpF32Workspace* ws,
                     Eigen::Ref<Eigen::MatrixXd> Y) const;

  // The layers, padded to whole vectors (public for the kernels).
  struct Layer {
    int n_in = 0;
    int vecs_out = 0;               // ceil(n_out / 8)
    Activation activation = Activation::kIdentity;
    std::vector<MlpF32Block> weight;  // weight[j * vecs_out + v]: outputs 8v..8v+7 of input j
    std::vector<MlpF32Block> bias;    // vecs_out, zero padded
  };
  using Forward = void (*)(const std::vector<Layer>& layers, MlpF32Block* a, MlpF32Block* b,
                           const float** out);

 private:
  std::vector<Layer> layers_;
  int max_vecs_ = 0;
  Eigen::VectorXd input_mean_, input_std_, output_mean_, output_std_;
  MlpKernel kernel_ = MlpKernel::kPortable;
  Forward forward_ = nullptr;
};

class MlpF32Workspace {
 public:
  explicit MlpF32Workspace(const MlpF32& net);

 private:
  friend class MlpF32;
  std::vector<MlpF32Block> a_, b_;  // ping-pong activations
};

}  // namespace kinoplan

#endif  // KINOPLAN_LEARNING_MLP_F32_H_
