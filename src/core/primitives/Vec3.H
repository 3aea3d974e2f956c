// A small 3-vector usable on host and device. 2-D runs use the x-z plane
// (as the paper) and keep y = 0.
#pragma once

#include "precision.H"

namespace sphFoam
{
template<class T>
struct Vec3
{
    T x, y, z;

    SPH_HD Vec3() : x(0), y(0), z(0) {}
    SPH_HD Vec3(T a, T b, T c) : x(a), y(b), z(c) {}
    template<class U>
    SPH_HD explicit Vec3(const Vec3<U>& v) : x(T(v.x)), y(T(v.y)), z(T(v.z)) {}

    SPH_HD T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    SPH_HD T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }

    SPH_HD Vec3& operator+=(const Vec3& b) { x += b.x; y += b.y; z += b.z; return *this; }
    SPH_HD Vec3& operator-=(const Vec3& b) { x -= b.x; y -= b.y; z -= b.z; return *this; }
    SPH_HD Vec3& operator*=(T s) { x *= s; y *= s; z *= s; return *this; }
};

template<class T> SPH_HD Vec3<T> operator+(Vec3<T> a, const Vec3<T>& b) { return a += b; }
template<class T> SPH_HD Vec3<T> operator-(Vec3<T> a, const Vec3<T>& b) { return a -= b; }
template<class T> SPH_HD Vec3<T> operator-(const Vec3<T>& a) { return Vec3<T>(-a.x, -a.y, -a.z); }
template<class T> SPH_HD Vec3<T> operator*(Vec3<T> a, T s) { return a *= s; }
template<class T> SPH_HD Vec3<T> operator*(T s, Vec3<T> a) { return a *= s; }
template<class T> SPH_HD T dot(const Vec3<T>& a, const Vec3<T>& b) { return a.x*b.x + a.y*b.y + a.z*b.z; }
template<class T> SPH_HD T magSqr(const Vec3<T>& a) { return dot(a, a); }

using rvec = Vec3<real>;    //!< computation precision
using dvec = Vec3<double>;  //!< positions and set-up
} // namespace sphFoam
