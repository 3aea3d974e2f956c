// An owning device buffer of n trivially copyable T (cudaMalloc, no managed
// memory), with host <-> device copies. Moves, does not copy.
#pragma once

#include "CudaCheck.H"

#include <cstddef>
#include <utility>
#include <vector>

namespace sphFoam
{
template<class T>
class DeviceArray
{
public:
    DeviceArray() = default;
    explicit DeviceArray(std::size_t n) { resize(n); }
    ~DeviceArray() { release(); }
    DeviceArray(const DeviceArray&) = delete;
    DeviceArray& operator=(const DeviceArray&) = delete;
    DeviceArray(DeviceArray&& o) noexcept : p_(std::exchange(o.p_, nullptr)), n_(std::exchange(o.n_, 0)) {}
    DeviceArray& operator=(DeviceArray&& o) noexcept
    {
        if (this != &o) { release(); p_ = std::exchange(o.p_, nullptr); n_ = std::exchange(o.n_, 0); }
        return *this;
    }

    //- Reallocate for n elements (contents lost when n changes).
    void resize(std::size_t n)
    {
        if (n == n_) return;
        release();
        if (n > 0) SPH_CUDA(cudaMalloc(reinterpret_cast<void**>(&p_), n * sizeof(T)));
        n_ = n;
    }

    void upload(const std::vector<T>& h)
    {
        resize(h.size());
        if (n_) SPH_CUDA(cudaMemcpy(p_, h.data(), n_ * sizeof(T), cudaMemcpyHostToDevice));
    }
    void download(std::vector<T>& h) const
    {
        h.resize(n_);
        if (n_) SPH_CUDA(cudaMemcpy(h.data(), p_, n_ * sizeof(T), cudaMemcpyDeviceToHost));
    }

    T* data() { return p_; }
    const T* data() const { return p_; }
    std::size_t size() const { return n_; }
    std::size_t bytes() const { return n_ * sizeof(T); }
    void swap(DeviceArray& o) noexcept { std::swap(p_, o.p_); std::swap(n_, o.n_); }

private:
    void release()
    {
        if (p_) cudaFree(p_);
        p_ = nullptr;
        n_ = 0;
    }
    T* p_ = nullptr;
    std::size_t n_ = 0;
};
} // namespace sphFoam
