// Libm-free helpers of the pair loop: expNegative against std::exp, ipow.
#include "sph/math/fastMath.H"

#include <gtest/gtest.h>

#include <cmath>

using namespace sphFoam;

// expNegative over [-87, 0] (the documented range; the Gaussian uses [-9, 0]).
// The reference is std::exp in double at the same (real) argument, so only the
// approximation is measured. 3e-7 is ~2.5 float ulps: the polynomial's
// truncation (f^7/7! ~ 1.2e-7 at |f| = ln2/2) plus the roundings of the Horner
// steps. In double builds expNegative is std::exp and the bound holds trivially.
TEST(FastMath, expNegativeRelativeError)
{
    double worst = 0, worstX = 0;
    long n = 0;
    for (double x = -87.0; x <= 0.0; x += 1.0 / 8192)
    {
        const real xr = real(x);
        const double ref = std::exp(double(xr));
        const double err = std::abs(double(expNegative(xr)) / ref - 1.0);
        if (err > worst) { worst = err; worstX = xr; }
        ++n;
    }
    // A few points between the sample (random-looking fractions).
    for (long i = 0; i < 200000; ++i)
    {
        const real xr = real(-87.0 * std::fmod(i * 0.6180339887498949, 1.0));
        const double err = std::abs(double(expNegative(xr)) / std::exp(double(xr)) - 1.0);
        if (err > worst) { worst = err; worstX = xr; }
    }
    RecordProperty("worstRelativeError", std::to_string(worst));
    EXPECT_LT(worst, 3e-7) << "worst at x = " << worstX << " (" << n << " samples)";
    EXPECT_EQ(expNegative(real(0)), real(1));
}

TEST(FastMath, expNegativeIsMonotone)
{
    // A kernel built on it must decrease with r: exp(-q^2) non-increasing on
    // the Gaussian's range, sampled at every 1/4096.
    real prev = expNegative(real(0));
    for (double x = -1.0 / 4096; x >= -9.0; x -= 1.0 / 4096)
    {
        const real e = expNegative(real(x));
        ASSERT_LE(e, prev) << "x = " << x;
        prev = e;
    }
}

TEST(FastMath, ipow)
{
    EXPECT_EQ(ipow(real(1.7), 0), real(1));
    EXPECT_EQ(ipow(real(2), 10), real(1024));
    EXPECT_EQ(ipow(real(-3), 3), real(-27));
    for (int n = 0; n <= 12; ++n)
        for (double x : {0.5, 0.97, 1.0, 1.03, 1.9})
        {
            const double ref = std::pow(double(real(x)), n);
            // n-bit squaring: at most ~2 log2(n) + 1 roundings (< 8 ulps here)
            EXPECT_NEAR(ipow(real(x), n), ref, 1e-6 * ref) << "x=" << x << " n=" << n;
        }
}
