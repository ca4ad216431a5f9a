// The compiled serial vector kernels (bondsim/solve/serial_kernels.h) against the
// SUNDIALS library's own N_V*_Serial functions, called directly, on random vectors,
// including the aliasing IDA relies on (z the same vector as an input).
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <cmath>
#include <random>
#include <vector>

#include "bondsim/solve/serial_kernels.h"

namespace {

constexpr sunindextype kN = 157;  // not a multiple of anything a kernel might unroll by

class SerialKernels : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &ctx_), 0);
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    for (int k = 0; k < 8; ++k) {
      N_Vector v = N_VNew_Serial(kN, ctx_);
      for (sunindextype i = 0; i < kN; ++i) NV_Ith_S(v, i) = u(rng);
      vec_.push_back(v);
    }
    // An id/mask vector of 0s and 1s and a positive weight vector.
    for (sunindextype i = 0; i < kN; ++i) {
      NV_Ith_S(vec_[6], i) = (i % 3 == 0) ? 0.0 : 1.0;
      NV_Ith_S(vec_[7], i) = std::fabs(NV_Ith_S(vec_[7], i)) + 0.1;
    }
  }
  void TearDown() override {
    for (N_Vector v : vec_) N_VDestroy(v);
    SUNContext_Free(&ctx_);
  }
  // A fresh vector with the compiled kernels and a copy of vec_[k]'s data.
  N_Vector compiled_copy(int k) {
    N_Vector v = N_VClone(vec_[static_cast<std::size_t>(k)]);
    N_VScale_Serial(1.0, vec_[static_cast<std::size_t>(k)], v);
    bondsim::solve::use_compiled_serial_kernels(v);
    owned_.push_back(v);
    return v;
  }
  N_Vector plain_copy(int k) {
    N_Vector v = N_VClone(vec_[static_cast<std::size_t>(k)]);
    N_VScale_Serial(1.0, vec_[static_cast<std::size_t>(k)], v);
    owned_.push_back(v);
    return v;
  }
  static double max_diff(N_Vector a, N_Vector b) {
    double m = 0.0;
    for (sunindextype i = 0; i < kN; ++i) m = std::fmax(m, std::fabs(NV_Ith_S(a, i) - NV_Ith_S(b, i)));
    return m;
  }
  ~SerialKernels() override {
    for (N_Vector v : owned_) N_VDestroy(v);
  }
  SUNContext ctx_ = nullptr;
  std::vector<N_Vector> vec_, owned_;
};

}  // namespace

// Elementwise operations: one or two roundings per element, identical to the library.
TEST_F(SerialKernels, ElementwiseOperationsMatchTheLibrary) {
  N_Vector x = compiled_copy(0), y = compiled_copy(1), z = compiled_copy(2), r = plain_copy(2);
  N_VLinearSum(0.7, x, -1.3, y, z);
  N_VLinearSum_Serial(0.7, vec_[0], -1.3, vec_[1], r);
  EXPECT_EQ(max_diff(z, r), 0.0);
  N_VLinearSum(2.0, z, 0.5, y, z);  // z aliased as input and output
  N_VLinearSum_Serial(2.0, r, 0.5, vec_[1], r);
  EXPECT_EQ(max_diff(z, r), 0.0);
  N_VScale(-3.0, x, z);
  N_VScale_Serial(-3.0, vec_[0], r);
  EXPECT_EQ(max_diff(z, r), 0.0);
  N_VProd(x, y, z);
  N_VProd_Serial(vec_[0], vec_[1], r);
  EXPECT_EQ(max_diff(z, r), 0.0);
  N_VDiv(x, y, z);
  N_VDiv_Serial(vec_[0], vec_[1], r);
  EXPECT_EQ(max_diff(z, r), 0.0);
  N_VAbs(x, z);
  N_VAbs_Serial(vec_[0], r);
  EXPECT_EQ(max_diff(z, r), 0.0);
  N_VInv(y, z);
  N_VInv_Serial(vec_[1], r);
  EXPECT_EQ(max_diff(z, r), 0.0);
  N_VAddConst(x, 0.25, z);
  N_VAddConst_Serial(vec_[0], 0.25, r);
  EXPECT_EQ(max_diff(z, r), 0.0);
  N_VConst(1.5, z);
  N_VConst_Serial(1.5, r);
  EXPECT_EQ(max_diff(z, r), 0.0);
}

// Reductions sum in the same order as the library: equal to the last bit.
TEST_F(SerialKernels, ReductionsMatchTheLibrary) {
  N_Vector x = compiled_copy(0), y = compiled_copy(1), w = compiled_copy(7), id = compiled_copy(6);
  EXPECT_EQ(N_VDotProd(x, y), N_VDotProd_Serial(vec_[0], vec_[1]));
  EXPECT_EQ(N_VMaxNorm(x), N_VMaxNorm_Serial(vec_[0]));
  EXPECT_EQ(N_VMin(x), N_VMin_Serial(vec_[0]));
  EXPECT_EQ(N_VWrmsNorm(x, w), N_VWrmsNorm_Serial(vec_[0], vec_[7]));
  EXPECT_EQ(N_VWrmsNormMask(x, w, id), N_VWrmsNormMask_Serial(vec_[0], vec_[7], vec_[6]));
  EXPECT_EQ(N_VWSqrSumLocal(x, w), N_VWSqrSumLocal_Serial(vec_[0], vec_[7]));
  EXPECT_EQ(N_VWSqrSumMaskLocal(x, w, id), N_VWSqrSumMaskLocal_Serial(vec_[0], vec_[7], vec_[6]));
}

// Fused and array operations: sums of up to six terms of O(1); pairwise addition may
// differ from the library's left-to-right order by a few ulp (1e-14 is ~40 ulp at 8).
TEST_F(SerialKernels, FusedAndArrayOperationsMatchTheLibrary) {
  std::vector<N_Vector> X, Xp;
  for (int k = 0; k < 6; ++k) {
    X.push_back(compiled_copy(k));
    Xp.push_back(plain_copy(k));
  }
  double c[6] = {0.9, -0.4, 1.7, 0.3, -1.1, 0.05};
  for (int nv = 1; nv <= 6; ++nv) {
    N_Vector z = compiled_copy(7), r = plain_copy(7);
    ASSERT_EQ(N_VLinearCombination(nv, c, X.data(), z), 0);
    ASSERT_EQ(N_VLinearCombination_Serial(nv, c, Xp.data(), r), 0);
    EXPECT_LT(max_diff(z, r), 1e-14) << nv << " vectors";
  }
  // z aliasing X[0], as IDA's predictor does.
  {
    N_Vector x0 = compiled_copy(0), r0 = plain_copy(0);
    std::vector<N_Vector> A = {x0, X[1], X[2]}, B = {r0, Xp[1], Xp[2]};
    ASSERT_EQ(N_VLinearCombination(3, c, A.data(), x0), 0);
    ASSERT_EQ(N_VLinearCombination_Serial(3, c, B.data(), r0), 0);
    EXPECT_LT(max_diff(x0, r0), 1e-14);
  }
  std::vector<N_Vector> Y = {compiled_copy(3), compiled_copy(4)}, Z = {compiled_copy(5), compiled_copy(6)};
  std::vector<N_Vector> Yp = {plain_copy(3), plain_copy(4)}, Zp = {plain_copy(5), plain_copy(6)};
  ASSERT_EQ(N_VScaleAddMulti(2, c, X[0], Y.data(), Z.data()), 0);
  ASSERT_EQ(N_VScaleAddMulti_Serial(2, c, Xp[0], Yp.data(), Zp.data()), 0);
  EXPECT_EQ(max_diff(Z[0], Zp[0]), 0.0);
  EXPECT_EQ(max_diff(Z[1], Zp[1]), 0.0);
  ASSERT_EQ(N_VLinearSumVectorArray(2, 0.5, X.data(), -2.0, Y.data(), Z.data()), 0);
  ASSERT_EQ(N_VLinearSumVectorArray_Serial(2, 0.5, Xp.data(), -2.0, Yp.data(), Zp.data()), 0);
  EXPECT_EQ(max_diff(Z[1], Zp[1]), 0.0);
  ASSERT_EQ(N_VScaleVectorArray(2, c, X.data(), Z.data()), 0);
  ASSERT_EQ(N_VScaleVectorArray_Serial(2, c, Xp.data(), Zp.data()), 0);
  EXPECT_EQ(max_diff(Z[0], Zp[0]), 0.0);
  ASSERT_EQ(N_VConstVectorArray(2, 3.0, Z.data()), 0);
  ASSERT_EQ(N_VConstVectorArray_Serial(2, 3.0, Zp.data()), 0);
  EXPECT_EQ(max_diff(Z[1], Zp[1]), 0.0);
}

TEST_F(SerialKernels, ClonesInheritTheKernels) {
  N_Vector x = compiled_copy(0);
  N_Vector c = N_VClone(x);
  owned_.push_back(c);
  EXPECT_EQ(c->ops->nvlinearcombination, x->ops->nvlinearcombination);
  EXPECT_NE(c->ops->nvlinearsum, vec_[0]->ops->nvlinearsum);
}
