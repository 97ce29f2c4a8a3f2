// odeval's contiguous N_Vector (odeval::sundials): each operation against
// values computed by hand, the edge cases of the reductions and masks, and
// every operation against SUNDIALS' serial vector on the same random data,
// bit for bit (the property that makes a CVODE run the same on both).

#include <odeval/sundials/contiguous_vector.hpp>

#include <nvector/nvector_serial.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <random>
#include <vector>

namespace odeval::testing {
namespace {

using sundials::VectorKind;
using sundials::VectorPtr;

class ContiguousVector : public ::testing::Test {
 protected:
  ContiguousVector() {
    SUNContext context = nullptr;
    EXPECT_EQ(SUNContext_Create(nullptr, &context), 0);
    context_.reset(context);
  }

  // An owned contiguous vector holding `values`.
  VectorPtr make(std::initializer_list<Real> values, VectorKind kind = VectorKind::odeval) {
    VectorPtr v = sundials::make_owned_vector(kind, static_cast<sunindextype>(values.size()), context_.get());
    EXPECT_TRUE(v);
    std::copy(values.begin(), values.end(), N_VGetArrayPointer(v.get()));
    return v;
  }
  static std::vector<Real> values(N_Vector v) {
    const Real* d = N_VGetArrayPointer(v);
    return {d, d + N_VGetLength(v)};
  }

  sundials::ContextPtr context_;
};

using Values = std::vector<Real>;

TEST_F(ContiguousVector, WrapsCallerStorageWithoutCopyAndClonesOwnTheirs) {
  std::vector<Real> storage{1, 2, 3};
  VectorPtr v = sundials::make_contiguous_vector(3, storage.data(), context_.get());
  ASSERT_TRUE(v);
  EXPECT_EQ(N_VGetVectorID(v.get()), SUNDIALS_NVEC_CUSTOM);
  EXPECT_TRUE(sundials::is_contiguous_vector(v.get()));
  EXPECT_EQ(N_VGetArrayPointer(v.get()), storage.data());
  EXPECT_EQ(N_VGetLength(v.get()), 3);
  sunindextype real_words = 0, integer_words = 0;
  N_VSpace(v.get(), &real_words, &integer_words);
  EXPECT_EQ(real_words, 3);
  EXPECT_EQ(integer_words, 1);

  N_VScale(2, v.get(), v.get());
  EXPECT_EQ(storage, (Values{2, 4, 6}));

  VectorPtr c(N_VClone(v.get()));
  ASSERT_TRUE(c);
  EXPECT_TRUE(sundials::is_contiguous_vector(c.get()));
  EXPECT_EQ(N_VGetLength(c.get()), 3);
  EXPECT_NE(N_VGetArrayPointer(c.get()), storage.data());
  N_VScale(1, v.get(), c.get());
  EXPECT_EQ(values(c.get()), (Values{2, 4, 6}));

  VectorPtr e(N_VCloneEmpty(v.get()));
  ASSERT_TRUE(e);
  EXPECT_EQ(N_VGetArrayPointer(e.get()), nullptr);
  EXPECT_EQ(N_VGetLength(e.get()), 3);
  N_VSetArrayPointer(storage.data(), e.get());
  EXPECT_EQ(N_VGetArrayPointer(e.get()), storage.data());

  VectorPtr serial(N_VNew_Serial(3, context_.get()));
  EXPECT_FALSE(sundials::is_contiguous_vector(serial.get()));
}

TEST_F(ContiguousVector, EmptyVectorAndKindNames) {
  VectorPtr v = sundials::make_owned_contiguous_vector(0, context_.get());
  ASSERT_TRUE(v);
  EXPECT_EQ(N_VGetLength(v.get()), 0);
  VectorPtr c(N_VClone(v.get()));
  EXPECT_TRUE(c);
  EXPECT_EQ(sundials::parse_vector_kind("odeval"), VectorKind::odeval);
  EXPECT_EQ(sundials::parse_vector_kind("sundials-serial"), VectorKind::serial);
  EXPECT_FALSE(sundials::parse_vector_kind("serial"));
  EXPECT_EQ(sundials::vector_kind_name(VectorKind::serial), "sundials-serial");
  EXPECT_FALSE(sundials::make_owned_contiguous_vector(-1, context_.get()));
}

TEST_F(ContiguousVector, ElementWiseOperations) {
  auto x = make({1, -2, 4, 0.5});
  auto y = make({3, 5, -8, 2});
  auto z = make({0, 0, 0, 0});

  N_VLinearSum(2, x.get(), 3, y.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{11, 11, -16, 7}));
  N_VLinearSum(1, x.get(), 1, y.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{4, 3, -4, 2.5}));
  N_VLinearSum(1, x.get(), -1, y.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{-2, -7, 12, -1.5}));
  N_VLinearSum(-1, x.get(), 1, y.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{2, 7, -12, 1.5}));
  N_VLinearSum(0.5, x.get(), 0.5, y.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{2, 1.5, -2, 1.25}));
  N_VLinearSum(2, x.get(), -2, y.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{-4, -14, 24, -3}));
  N_VLinearSum(-1, x.get(), 2, y.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{5, 12, -20, 3.5}));
  N_VLinearSum(1, x.get(), 2, y.get(), x.get());  // in place: x += 2 y
  EXPECT_EQ(values(x.get()), (Values{7, 8, -12, 4.5}));

  auto a = make({1, -2, 4, 0.5});
  N_VConst(3, z.get());
  EXPECT_EQ(values(z.get()), (Values{3, 3, 3, 3}));
  N_VProd(a.get(), y.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{3, -10, -32, 1}));
  N_VDiv(a.get(), y.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{1.0 / 3, -0.4, -0.5, 0.25}));
  N_VScale(-2, a.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{-2, 4, -8, -1}));
  N_VAbs(z.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{2, 4, 8, 1}));
  N_VInv(a.get(), z.get());
  EXPECT_EQ(values(z.get()), (Values{1, -0.5, 0.25, 2}));
  N_VAddConst(a.get(), -1, z.get());
  EXPECT_EQ(values(z.get()), (Values{0, -3, 3, -0.5}));
  N_VCompare(1, a.get(), z.get());  // |a_i| >= 1
  EXPECT_EQ(values(z.get()), (Values{1, 1, 1, 0}));
}

TEST_F(ContiguousVector, Reductions) {
  auto x = make({3, -4, 0, 12});
  auto w = make({1, 0.5, 7, 0.25});
  auto y = make({1, 2, 3, 4});
  EXPECT_EQ(N_VDotProd(x.get(), y.get()), 3 - 8 + 0 + 48);
  EXPECT_EQ(N_VMaxNorm(x.get()), 12);
  EXPECT_EQ(N_VMin(x.get()), -4);
  EXPECT_EQ(N_VL1Norm(x.get()), 19);
  // (x w) = (3, -2, 0, 3): sum of squares 22
  EXPECT_EQ(N_VWL2Norm(x.get(), w.get()), std::sqrt(22.0));
  EXPECT_EQ(N_VWrmsNorm(x.get(), w.get()), std::sqrt(22.0 / 4));
  // The mask keeps id > 0 (not id != 0) but still divides by the full length.
  auto id = make({1, -1, 1, 0});
  EXPECT_EQ(N_VWrmsNormMask(x.get(), w.get(), id.get()), std::sqrt(9.0 / 4));
  auto none = make({0, 0, 0, 0});
  EXPECT_EQ(N_VWrmsNormMask(x.get(), w.get(), none.get()), 0);
  auto single = make({-7});
  EXPECT_EQ(N_VMin(single.get()), -7);
  EXPECT_EQ(N_VMaxNorm(single.get()), 7);
}

TEST_F(ContiguousVector, MinQuotientSkipsZeroDenominators) {
  auto num = make({1, -6, 5, 8});
  auto denom = make({0, 3, 0, 2});
  EXPECT_EQ(N_VMinQuotient(num.get(), denom.get()), -2);  // min(-6/3, 8/2)
  auto zeros = make({0, 0, 0, 0});
  EXPECT_EQ(N_VMinQuotient(num.get(), zeros.get()), SUN_BIG_REAL);
  auto positive = make({1, 1, 1, 1});
  auto big = make({1e300, 1e300, 1e300, 1e300});
  EXPECT_EQ(N_VMinQuotient(big.get(), positive.get()), 1e300);
}

TEST_F(ContiguousVector, InvTestLeavesZeroEntriesAndReportsThem) {
  auto x = make({2, 0, -4});
  auto z = make({9, 9, 9});
  EXPECT_EQ(N_VInvTest(x.get(), z.get()), SUNFALSE);
  EXPECT_EQ(values(z.get()), (Values{0.5, 9, -0.25}));
  auto nonzero = make({2, 8, -4});
  EXPECT_EQ(N_VInvTest(nonzero.get(), z.get()), SUNTRUE);
  EXPECT_EQ(values(z.get()), (Values{0.5, 0.125, -0.25}));
}

TEST_F(ContiguousVector, ConstraintMask) {
  // c = 2: x > 0; c = 1: x >= 0; c = -2: x < 0; c = -1: x <= 0; c = 0: none.
  auto c = make({2, 2, 1, 1, 1, -2, -2, -1, -1, 0, 0});
  auto x = make({1, 0, 0, -1e-300, 3, -1, 0, 0, 1e-300, -5, 0});
  auto m = make({7, 7, 7, 7, 7, 7, 7, 7, 7, 7, 7});
  EXPECT_EQ(N_VConstrMask(c.get(), x.get(), m.get()), SUNFALSE);
  EXPECT_EQ(values(m.get()), (Values{0, 1, 0, 1, 0, 0, 1, 0, 1, 0, 0}));
  auto ok = make({1, 1, 1, 1, 1, -1, -1, -1, -1, -5, 0});
  EXPECT_EQ(N_VConstrMask(c.get(), ok.get(), m.get()), SUNTRUE);
  EXPECT_EQ(values(m.get()), Values(11, 0));
}

TEST_F(ContiguousVector, FusedOperations) {
  auto a = make({1, 2, 3});
  auto b = make({10, 20, 30});
  auto c = make({100, 200, 300});
  auto z = make({0, 0, 0});
  Real coefficients[3] = {2, -1, 0.5};
  N_Vector X[3] = {a.get(), b.get(), c.get()};
  ASSERT_EQ(N_VLinearCombination(3, coefficients, X, z.get()), 0);
  EXPECT_EQ(values(z.get()), (Values{42, 84, 126}));
  // In place on the first term, and with the result among the later terms
  // (element by element, as SUNDIALS' own loop over N_VLinearSum).
  X[0] = z.get();
  ASSERT_EQ(N_VLinearCombination(3, coefficients, X, z.get()), 0);
  EXPECT_EQ(values(z.get()), (Values{124, 248, 372}));
  N_Vector Y[2] = {b.get(), z.get()};
  Real twice[2] = {1, 2};
  ASSERT_EQ(N_VLinearCombination(2, twice, Y, z.get()), 0);  // z = b, then z += 2 z
  EXPECT_EQ(values(z.get()), (Values{30, 60, 90}));

  auto y0 = make({1, 1, 1});
  auto y1 = make({2, 2, 2});
  auto z0 = make({0, 0, 0});
  auto z1 = make({0, 0, 0});
  Real scales[2] = {2, -1};
  N_Vector Ys[2] = {y0.get(), y1.get()};
  N_Vector Zs[2] = {z0.get(), z1.get()};
  ASSERT_EQ(N_VScaleAddMulti(2, scales, a.get(), Ys, Zs), 0);
  EXPECT_EQ(values(z0.get()), (Values{3, 5, 7}));
  EXPECT_EQ(values(z1.get()), (Values{1, 0, -1}));
  ASSERT_EQ(N_VScaleAddMulti(2, scales, a.get(), Ys, Ys), 0);
  EXPECT_EQ(values(y0.get()), (Values{3, 5, 7}));
  EXPECT_EQ(values(y1.get()), (Values{1, 0, -1}));
}

// Every operation on both vectors, same inputs, compared bit for bit; the
// length crosses the fused operations' blocks.
class SameAsSerial : public ContiguousVector {
 protected:
  static constexpr sunindextype kLength = 1237;

  struct Pair {
    VectorPtr odeval;
    VectorPtr serial;
  };
  Pair random_pair(std::mt19937_64& rng, bool with_zeros = false) {
    Pair p{sundials::make_owned_vector(VectorKind::odeval, kLength, context_.get()),
           sundials::make_owned_vector(VectorKind::serial, kLength, context_.get())};
    std::uniform_real_distribution<Real> u(-3, 3);
    for (sunindextype i = 0; i < kLength; ++i) {
      const Real value = with_zeros && i % 7 == 0 ? 0 : u(rng);
      N_VGetArrayPointer(p.odeval.get())[i] = value;
      N_VGetArrayPointer(p.serial.get())[i] = value;
    }
    return p;
  }
  static void expect_same(const Pair& p, const char* what) {
    EXPECT_EQ(std::memcmp(N_VGetArrayPointer(p.odeval.get()), N_VGetArrayPointer(p.serial.get()),
                          sizeof(Real) * static_cast<std::size_t>(kLength)),
              0)
        << what;
  }
};

TEST_F(SameAsSerial, EveryOperationBitForBit) {
  std::mt19937_64 rng(20261214);
  Pair x = random_pair(rng), y = random_pair(rng), z = random_pair(rng), w = random_pair(rng);
  Pair zeros = random_pair(rng, true);
  // Both vectors, the same call: f(pick) with pick = &Pair::odeval, then &Pair::serial.
  auto both = [](auto&& f) {
    f(&Pair::odeval);
    f(&Pair::serial);
  };
  const Real coefficients[] = {1, -1, 0.3, -0.3, -0.7, 2.5, 0};
  for (Real a : coefficients) {
    for (Real b : coefficients) {
      both([&](auto pick) { N_VLinearSum(a, (x.*pick).get(), b, (y.*pick).get(), (z.*pick).get()); });
      expect_same(z, "linear sum");
      both([&](auto pick) { N_VLinearSum(a, (x.*pick).get(), b, (z.*pick).get(), (z.*pick).get()); });
      expect_same(z, "linear sum into y");
      both([&](auto pick) { N_VLinearSum(a, (z.*pick).get(), b, (y.*pick).get(), (z.*pick).get()); });
      expect_same(z, "linear sum into x");
    }
    both([&](auto pick) { N_VScale(a, (x.*pick).get(), (z.*pick).get()); });
    expect_same(z, "scale");
    both([&](auto pick) { N_VScale(a, (z.*pick).get(), (z.*pick).get()); });
    expect_same(z, "scale in place");
    both([&](auto pick) { N_VAddConst((x.*pick).get(), a, (z.*pick).get()); });
    expect_same(z, "add constant");
    both([&](auto pick) { N_VCompare(std::abs(a), (x.*pick).get(), (z.*pick).get()); });
    expect_same(z, "compare");
  }
  both([&](auto pick) { N_VProd((x.*pick).get(), (y.*pick).get(), (z.*pick).get()); });
  expect_same(z, "product");
  both([&](auto pick) { N_VDiv((x.*pick).get(), (y.*pick).get(), (z.*pick).get()); });
  expect_same(z, "divide");
  both([&](auto pick) { N_VAbs((x.*pick).get(), (z.*pick).get()); });
  expect_same(z, "abs");
  both([&](auto pick) { N_VInv((x.*pick).get(), (z.*pick).get()); });
  expect_same(z, "inverse");
  both([&](auto pick) { EXPECT_EQ(N_VInvTest((zeros.*pick).get(), (z.*pick).get()), SUNFALSE); });
  expect_same(z, "inverse test");
  both([&](auto pick) { N_VConst(0.25, (z.*pick).get()); });
  expect_same(z, "const");

  EXPECT_EQ(N_VDotProd(x.odeval.get(), y.odeval.get()), N_VDotProd(x.serial.get(), y.serial.get()));
  EXPECT_EQ(N_VMaxNorm(x.odeval.get()), N_VMaxNorm(x.serial.get()));
  EXPECT_EQ(N_VMin(x.odeval.get()), N_VMin(x.serial.get()));
  EXPECT_EQ(N_VL1Norm(x.odeval.get()), N_VL1Norm(x.serial.get()));
  EXPECT_EQ(N_VWrmsNorm(x.odeval.get(), w.odeval.get()), N_VWrmsNorm(x.serial.get(), w.serial.get()));
  EXPECT_EQ(N_VWrmsNormMask(x.odeval.get(), w.odeval.get(), y.odeval.get()),
            N_VWrmsNormMask(x.serial.get(), w.serial.get(), y.serial.get()));
  EXPECT_EQ(N_VWL2Norm(x.odeval.get(), w.odeval.get()), N_VWL2Norm(x.serial.get(), w.serial.get()));
  EXPECT_EQ(N_VMinQuotient(x.odeval.get(), zeros.odeval.get()), N_VMinQuotient(x.serial.get(), zeros.serial.get()));
  EXPECT_EQ(N_VWSqrSumLocal(x.odeval.get(), w.odeval.get()), N_VWSqrSumLocal(x.serial.get(), w.serial.get()));

  // Constraints from {-2, -1, 0, 1, 2}.
  Pair c = random_pair(rng);
  both([&](auto pick) {
    Real* d = N_VGetArrayPointer((c.*pick).get());
    for (sunindextype i = 0; i < kLength; ++i) d[i] = std::round(d[i] * 2 / 3);
  });
  bool results[2];
  int k = 0;
  both([&](auto pick) { results[k++] = N_VConstrMask((c.*pick).get(), (x.*pick).get(), (z.*pick).get()); });
  EXPECT_EQ(results[0], results[1]);
  expect_same(z, "constraint mask");

  // The fused operations against the serial vector's, which are SUNDIALS'
  // generic loops over N_VScale and N_VLinearSum (disabled by default).
  for (int nvec = 1; nvec <= 5; ++nvec) {
    Pair terms[5] = {random_pair(rng), random_pair(rng), random_pair(rng), random_pair(rng), random_pair(rng)};
    Real weights[5] = {1, -0.3, 0.7, -1, 2.5};
    for (int first_is_result = 0; first_is_result < 2; ++first_is_result) {
      both([&](auto pick) {
        N_Vector X[5];
        for (int i = 0; i < 5; ++i) X[i] = (terms[i].*pick).get();
        if (first_is_result) X[0] = (z.*pick).get();
        EXPECT_EQ(N_VLinearCombination(nvec, weights, X, (z.*pick).get()), 0);
      });
      expect_same(z, "linear combination");
    }
    both([&](auto pick) {
      N_Vector Y[5], Z[5];
      for (int i = 0; i < 5; ++i) {
        Y[i] = (terms[i].*pick).get();
        Z[i] = i % 2 ? Y[i] : (w.*pick).get();
      }
      EXPECT_EQ(N_VScaleAddMulti(nvec, weights, (x.*pick).get(), Y, Z), 0);
    });
    for (int i = 0; i < 5; ++i) expect_same(terms[i], "scale add multi");
    expect_same(w, "scale add multi");
  }
}

}  // namespace
}  // namespace odeval::testing
