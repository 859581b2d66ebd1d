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
// One kernel body, written with GCC/clang vector extensions, compiled three
// times: for the build's baseline target (x86-64: SSE2, the portable
// default build; 4-float vectors), with __attribute__((target("avx2,fma")))
// (8-float vectors) and with target("avx512f") (16-float vectors). The
// constructor picks, for kAuto, the widest the CPU has (BestMlpKernel:
// __builtin_cpu_supports, which also checks that the OS saves the YMM / ZMM
// registers); the choice is stored in the object (no global state), so tests
// can run every kernel on the same inputs. The AVX2 kernel rounds a*b+c once
// (FMA), the portable one twice; both add the products of a layer in the
// same order, 8 output vectors per pass over the inputs. The AVX-512 kernel
// (issue 11) holds a 64-wide layer in 4 vectors, too few independent FMA
// chains to hide the FMA latency, so it sums the even and the odd inputs in
// two chains each and adds them at the end (8 chains), and a narrow output
// layer in 8 chains instead of 4: another order of the same sums. The
// kernels' outputs differ in the last float bits, so the car's plans may
// differ between CPUs (within the tolerances measured below); on one CPU
// they are deterministic. Speed (default build, CPU time, one core, load
// 5-5.6, 2026-12-15): controller pass portable / AVX2 / AVX-512 0.75 / 0.30
// / 0.19 us, cost-to-go over 32 candidates 13.6 / 5.5 / 4.7 us
// (learning/mlp_benchmark, BM_ControllerForwardF32, BM_CostToGoBatchF32).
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

// Storage of 16 floats (one AVX-512 vector), 64-byte aligned; the kernels
// read and write it through may_alias vector types.
struct alignas(64) MlpF32Block {
  float f[16];
};

enum class MlpKernel : int {
  kAuto = 0,      // the best this CPU runs: AVX-512, else AVX2 + FMA, else portable
  kPortable = 1,  // the build's baseline instruction set
  kAvx2Fma = 2,   // refused (CHECK) on a CPU without AVX2 and FMA
  kAvx512 = 3,    // AVX-512F; refused (CHECK) on a CPU without it
};

// "auto", "portable", "avx2_fma", "avx512".
const char* MlpKernelName(MlpKernel kernel);
// True when this CPU (and OS) can run the kAvx2Fma kernel.
bool CpuHasAvx2Fma();
// True when this CPU (and OS: the ZMM state) can run the kAvx512 kernel.
bool CpuHasAvx512();
// True when this CPU runs `kernel` (kAuto and kPortable: always).
bool CpuSupports(MlpKernel kernel);
// The kernel kAuto picks on this CPU.
MlpKernel BestMlpKernel();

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
    int n_out = 0;
    int vecs_out = 0;               // ceil(n_out / 16): blocks per input
    Activation activation = Activation::kIdentity;
    std::vector<MlpF32Block> weight;  // weight[j * vecs_out + v]: outputs 16v..16v+15 of input j
    std::vector<MlpF32Block> bias;    // vecs_out, zero padded
  };
  using Forward = void (*)(const std::vector<Layer>& layers, MlpF32Block* a, MlpF32Block* b,
                           const float** out);

 private:
  std::vector<Layer> layers_;
  int max_vecs_ = 0;
  // input_scale_ = 1 / input_std (a product instead of a division on the
  // rollout's critical path; the float inputs differ at most in rare ties).
  Eigen::VectorXd input_mean_, input_scale_, output_mean_, output_std_;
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
