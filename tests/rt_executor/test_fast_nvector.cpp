// The -O3 serial vector kernels must reproduce SUNDIALS' own serial kernels bit for bit (so CVODE
// runs are unchanged by them): every kernel, random data, and the special coefficients at which
// N_VLinearSum switches formulas (1, −1, a = b, a = −b) and the aliased forms (z = x, z = y).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <sundials/sundials_context.h>

#include <cstring>
#include <vector>

#include "platoon/rt_executor/fast_nvector.hpp"

using platoon::rt::use_fast_serial_kernels;

namespace {

struct Vectors {
  SUNContext ctx = nullptr;
  std::vector<N_Vector> lib, fast;  // same data, library ops vs fast ops
  explicit Vectors(const std::vector<std::vector<double>>& data) {
    SUNContext_Create(nullptr, &ctx);
    for (const auto& d : data) {
      const auto n = static_cast<sunindextype>(d.size());
      N_Vector a = N_VNew_Serial(n, ctx), b = N_VNew_Serial(n, ctx);
      use_fast_serial_kernels(b);
      std::memcpy(NV_DATA_S(a), d.data(), d.size() * sizeof(double));
      std::memcpy(NV_DATA_S(b), d.data(), d.size() * sizeof(double));
      lib.push_back(a);
      fast.push_back(b);
    }
  }
  ~Vectors() {
    for (auto v : lib) N_VDestroy(v);
    for (auto v : fast) N_VDestroy(v);
    SUNContext_Free(&ctx);
  }
  Vectors(const Vectors&) = delete;
  Vectors& operator=(const Vectors&) = delete;
  // Every vector's data equal byte for byte between the two sets.
  bool same() const {
    for (std::size_t k = 0; k < lib.size(); ++k)
      if (std::memcmp(NV_DATA_S(lib[k]), NV_DATA_S(fast[k]),
                      static_cast<std::size_t>(NV_LENGTH_S(lib[k])) * sizeof(double)) != 0)
        return false;
    return true;
  }
};

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

rc::Gen<double> coefficient(double other) {
  // The values N_VLinearSum treats specially, plus arbitrary ones and ±other (a = b, a = −b).
  return rc::gen::oneOf(
      rc::gen::element(1.0, -1.0, 0.0, other, -other),
      rc::gen::map(rc::gen::inRange(-100000, 100000), [](int k) { return k / 977.0; }));
}

}  // namespace

RC_GTEST_PROP(FastNVector, EveryKernelMatchesTheLibraryBitForBit, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 40);
  const auto entry = rc::gen::oneOf(
      rc::gen::just(0.0), rc::gen::map(rc::gen::inRange(-1000000, 1000000),
                                       [](int k) { return k * 1.37e-3 + 1e-9 * (k % 7); }));
  std::vector<std::vector<double>> data(3);
  for (auto& d : data) d = *rc::gen::container<std::vector<double>>(n, entry);
  Vectors v(data);
  const auto& L = v.lib;
  const auto& F = v.fast;

  const double a = *rc::gen::map(rc::gen::inRange(-5000, 5000), [](int k) { return k / 61.0; });
  const double b = *coefficient(a);
  const double c = *coefficient(a);
  // Output aliasing: 0 → a separate z, 1 → z = x, 2 → z = y.
  const int alias = *rc::gen::inRange(0, 3);
  const auto z_of = [&](const std::vector<N_Vector>& s) {
    return alias == 1 ? s[0] : alias == 2 ? s[1] : s[2];
  };

  N_VLinearSum_Serial(a, L[0], b, L[1], z_of(L));
  N_VLinearSum(a, F[0], b, F[1], z_of(F));
  RC_ASSERT(v.same());
  N_VLinearSum_Serial(b, L[0], c, L[1], z_of(L));
  N_VLinearSum(b, F[0], c, F[1], z_of(F));
  RC_ASSERT(v.same());
  N_VScale_Serial(c, L[1], z_of(L));
  N_VScale(c, F[1], z_of(F));
  RC_ASSERT(v.same());
  N_VProd_Serial(L[0], L[1], L[2]);
  N_VProd(F[0], F[1], F[2]);
  RC_ASSERT(v.same());
  N_VAbs_Serial(L[1], L[2]);
  N_VAbs(F[1], F[2]);
  RC_ASSERT(v.same());
  N_VAddConst_Serial(L[2], a, L[1]);
  N_VAddConst(F[2], a, F[1]);
  RC_ASSERT(v.same());
  N_VCompare_Serial(0.5, L[0], L[2]);
  N_VCompare(0.5, F[0], F[2]);
  RC_ASSERT(v.same());
  RC_ASSERT(N_VInvTest_Serial(L[0], L[1]) == N_VInvTest(F[0], F[1]));
  RC_ASSERT(v.same());
  RC_ASSERT(same_bits(N_VWrmsNorm_Serial(L[0], L[1]), N_VWrmsNorm(F[0], F[1])));
  RC_ASSERT(same_bits(N_VWSqrSumLocal_Serial(L[1], L[0]), N_VWSqrSumLocal(F[1], F[0])));
  RC_ASSERT(same_bits(N_VDotProd_Serial(L[0], L[1]), N_VDotProd(F[0], F[1])));
  RC_ASSERT(same_bits(N_VMaxNorm_Serial(L[0]), N_VMaxNorm(F[0])));
  RC_ASSERT(same_bits(N_VMin_Serial(L[1]), N_VMin(F[1])));
  N_VConst_Serial(c, L[2]);
  N_VConst(c, F[2]);
  RC_ASSERT(v.same());
  N_VAddConst_Serial(L[2], 3.0, L[2]);  // keep the divisors away from zero
  N_VAddConst(F[2], 3.0, F[2]);
  N_VDiv_Serial(L[0], L[2], L[1]);
  N_VDiv(F[0], F[2], F[1]);
  RC_ASSERT(v.same());
  N_VInv_Serial(L[2], L[0]);
  N_VInv(F[2], F[0]);
  RC_ASSERT(v.same());
}

// Clones (CVODE's work vectors) inherit the fast kernels.
TEST(FastNVector, ClonesInheritTheKernels) {
  SUNContext ctx = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  N_Vector v = N_VNew_Serial(4, ctx);
  const auto library_sum = v->ops->nvlinearsum;
  use_fast_serial_kernels(v);
  EXPECT_NE(v->ops->nvlinearsum, library_sum);
  N_Vector w = N_VClone(v);
  EXPECT_EQ(w->ops->nvlinearsum, v->ops->nvlinearsum);
  EXPECT_EQ(w->ops->nvwrmsnorm, v->ops->nvwrmsnorm);
  N_VDestroy(w);
  N_VDestroy(v);
  SUNContext_Free(&ctx);
}
