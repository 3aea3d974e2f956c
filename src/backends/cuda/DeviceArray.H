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
    DeviceArray(DeviceArray&& o) noexcept
        : p_(std::exchange(o.p_, nullptr)), n_(std::exchange(o.n_, 0)), capacity_(std::exchange(o.capacity_, 0))
    {}
    DeviceArray& operator=(DeviceArray&& o) noexcept
    {
        if (this != &o)
        {
            release();
            p_ = std::exchange(o.p_, nullptr);
            n_ = std::exchange(o.n_, 0);
            capacity_ = std::exchange(o.capacity_, 0);
        }
        return *this;
    }

    //- n elements (contents undefined when n changes). The allocation stays while
    //  n fits in it, and a growth takes 1/16 headroom: an inflow channel's
    //  fluid changes its count by a few particles at every rebuild (~every
    //  40 steps), and cudaFree/cudaMalloc synchronise the device each time.
    void resize(std::size_t n)
    {
        if (n == n_) return;
        if (n > 0 && n <= capacity_) { n_ = n; return; }
        const std::size_t grown = n_ > 0 ? n + n / 16 : n;   // the first allocation is exact
        release();
        if (n > 0) SPH_CUDA(cudaMalloc(reinterpret_cast<void**>(&p_), grown * sizeof(T)));
        n_ = n;
        capacity_ = n > 0 ? grown : 0;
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
    void swap(DeviceArray& o) noexcept
    {
        std::swap(p_, o.p_);
        std::swap(n_, o.n_);
        std::swap(capacity_, o.capacity_);
    }

private:
    void release()
    {
        if (p_) cudaFree(p_);
        p_ = nullptr;
        n_ = 0;
        capacity_ = 0;
    }
    T* p_ = nullptr;
    std::size_t n_ = 0;
    std::size_t capacity_ = 0;   //!< elements allocated (>= n_)
};
} // namespace sphFoam
