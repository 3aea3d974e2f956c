// What an instruction set's compilation of the vector loop registers: its
// pairs<Pair> for every pair type of cpuOptions::Compiled (both dimensions),
// by the pair's type. Included by VectorPairsAvx2.C and VectorPairsAvx512.C
// after VectorPairLoop.H; types only (the option lists), no inline code.
#pragma once

#include "VectorPairs.H"

#include "CompiledOptions.H"

namespace sphFoam::SPHFOAM_VECTOR_NAMESPACE
{
using AddEntry = void (*)(void* table, std::type_index pair, detail::AnyVectorPairs fn);

template<int Dim, class... Kernels, class... Viscosities, class... Diffusions>
void registerSet(void* table, AddEntry add, OptionList<Kernels...>, OptionList<Viscosities...>, OptionList<Diffusions...>)
{
    auto one = [&](auto kernel, auto viscosity, auto diffusion)
    {
        using Pair = FluidPair<typename decltype(kernel)::type::template type<Dim>, typename decltype(viscosity)::type,
                               typename decltype(diffusion)::type>;
        add(table, typeid(Pair), reinterpret_cast<detail::AnyVectorPairs>(&pairs<Pair>));
    };
    auto byDiffusion = [&](auto k, auto v) { (one(k, v, Tag<Diffusions>{}), ...); };
    auto byViscosity = [&](auto k) { (byDiffusion(k, Tag<Viscosities>{}), ...); };
    (byViscosity(Tag<Kernels>{}), ...);
}

template<class... Sets>
void registerCompiled(void* table, AddEntry add, CompiledSets<Sets...>)
{
    (registerSet<2>(table, add, typename Sets::kernels{}, typename Sets::viscosities{}, typename Sets::diffusions{}), ...);
    (registerSet<3>(table, add, typename Sets::kernels{}, typename Sets::viscosities{}, typename Sets::diffusions{}), ...);
}
} // namespace sphFoam::SPHFOAM_VECTOR_NAMESPACE
