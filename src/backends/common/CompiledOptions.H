// Which combinations of the options table (sph/options/SchemeOptions.H) each
// back end compiles, and the one dispatch from a scene's names to them.
//
// A back end's Compiled is a list of OptionSets, each a cross product of lists
// of the table's options; its instantiations are exactly those products, its
// "not compiled" message lists them (describeCompiled). A new option in the
// table is compiled by the CPU back end at once (its sets take whole lists);
// the CUDA back end names what it compiles (each instantiation ~3 s of nvcc).
#pragma once

#include "sph/options/SchemeOptions.H"
#include "sph/pair/FluidPair.H"

#include "case/SceneParameters.H"

#include <string>
#include <type_traits>
#include <vector>

namespace sphFoam
{
template<class Kernels, class Viscosities, class Diffusions, class Frictions>
struct OptionSet
{
    using kernels = Kernels;
    using viscosities = Viscosities;
    using diffusions = Diffusions;
    using frictions = Frictions;
};

template<class... Sets>
struct CompiledSets
{
};

namespace cpuOptions
{
//- Every option with the artificial viscosity (24 a dimension); the laminar
//  viscosity with every kernel, without wall friction (the Boundary Friction
//  Force is a rough turbulent wall, not a laminar flow's) and without
//  Molteni-Colagrossi (its drift under gravity: Fourtakas is the fix), 8.
using LaminarDiffusions = OptionList<NoDensityDiffusion, DensityDiffusionFourtakas2019>;
using Compiled = CompiledSets<
    OptionSet<options::Kernels, OptionList<options::Artificial>, options::Diffusions, options::Frictions>,
    OptionSet<options::Kernels, OptionList<options::Laminar>, LaminarDiffusions, OptionList<NoFriction>>>;
} // namespace cpuOptions

namespace cudaOptions
{
//- The paper's schemes (open channels, the dam break: 16 instantiations), and
//  the smooth C4 kernel with either viscosity for laminar and validation flows,
//  without wall friction (8). One .cu file per dimension and kernel of
//  Kernels (CudaBackend<Dim>D<Kernel>.cu), ~4 instantiations each.
using Kernels = OptionList<options::Gaussian, options::WendlandC2, options::WendlandC4>;
using GpuDiffusions = OptionList<NoDensityDiffusion, DensityDiffusionFourtakas2019>;
using Compiled = CompiledSets<
    OptionSet<OptionList<options::Gaussian, options::WendlandC2>, OptionList<options::Artificial>, GpuDiffusions, options::Frictions>,
    OptionSet<OptionList<options::WendlandC4>, options::Viscosities, GpuDiffusions, OptionList<NoFriction>>>;
} // namespace cudaOptions

//- The sets of a Compiled restricted to one kernel option (a set without it
//  keeps no kernel): what one .cu file per kernel instantiates.
template<class KernelOpt, class Set>
using SetForKernel = OptionSet<std::conditional_t<listHolds<KernelOpt>(typename Set::kernels{}), OptionList<KernelOpt>, OptionList<>>,
                               typename Set::viscosities, typename Set::diffusions, typename Set::frictions>;
template<class KernelOpt, class... Sets>
CompiledSets<SetForKernel<KernelOpt, Sets>...> forKernel(CompiledSets<Sets...>) { return {}; }

//- make(Tag<KernelOption>, Tag<Viscosity>, Tag<Diffusion>, Tag<Friction>) for
//  the scene's options when a set of the Compiled holds them; false otherwise.
//  Instantiates make for every combination of the sets (the back ends' list of
//  instantiations).
template<class Set, class Maker>
bool makeFromSet(const SceneParameters& s, Maker& make)
{
    const std::string friction = s.frictionModel();
    return pickOption(typename Set::kernels{}, s.kernel, [&](auto k) {
        return pickOption(typename Set::viscosities{}, s.viscosity, [&](auto v) {
            return pickOption(typename Set::diffusions{}, s.densityDiffusion, [&](auto d) {
                return pickOption(typename Set::frictions{}, friction, [&](auto f) { return make(k, v, d, f); });
            });
        });
    });
}

template<class... Sets, class Maker>
bool makeFromCompiled(CompiledSets<Sets...>, const SceneParameters& s, Maker&& make)
{
    return (makeFromSet<Sets>(s, make) || ...);
}

//- Whether a Compiled holds the scene's combination (instantiates nothing heavy).
template<class Compiled>
bool compiles(const SceneParameters& s)
{
    return makeFromCompiled(Compiled{}, s, [](auto, auto, auto, auto) { return true; });
}

template<class Set>
std::string describeSet()
{
    return "kernel " + joinNames(optionNames(typename Set::kernels{})) + " x viscosity "
         + joinNames(optionNames(typename Set::viscosities{})) + " x density diffusion "
         + joinNames(optionNames(typename Set::diffusions{})) + " x friction "
         + joinNames(optionNames(typename Set::frictions{}));
}

//- "dimension 2, 3 x kernel gaussian, wendlandC2 x viscosity artificial x ...; kernel ..."
template<class... Sets>
std::string describeCompiled(CompiledSets<Sets...>)
{
    return "dimension 2, 3 x " + joinNames({describeSet<Sets>()...}, "; dimension 2, 3 x ");
}

//- What of the scene a Compiled lacks: "kernel 'cubicSpline'", or the
//  combination when each option alone is compiled somewhere.
template<class... Sets>
std::string notCompiled(CompiledSets<Sets...>, const SceneParameters& s)
{
    const auto anyHolds = [](const std::string& name, std::vector<std::vector<std::string>> lists) {
        for (const auto& l : lists)
            for (const auto& n : l)
                if (n == name) return true;
        return false;
    };
    if (!anyHolds(s.kernel, {optionNames(typename Sets::kernels{})...})) return "kernel '" + s.kernel + "'";
    if (!anyHolds(s.viscosity, {optionNames(typename Sets::viscosities{})...})) return "viscosity '" + s.viscosity + "'";
    if (!anyHolds(s.densityDiffusion, {optionNames(typename Sets::diffusions{})...}))
        return "density diffusion '" + s.densityDiffusion + "'";
    return "the combination kernel " + s.kernel + ", viscosity " + s.viscosity + ", density diffusion "
         + s.densityDiffusion + ", friction " + s.frictionModel();
}

//- Every combination of a Compiled by name, in its order (for tests and logs).
struct OptionNames
{
    std::string kernel, viscosity, diffusion, friction;
};
template<class... Sets>
std::vector<OptionNames> compiledCombinations(CompiledSets<Sets...>)
{
    std::vector<OptionNames> out;
    const auto add = [&](auto set) {
        using Set = typename decltype(set)::type;
        for (const auto& k : optionNames(typename Set::kernels{}))
            for (const auto& v : optionNames(typename Set::viscosities{}))
                for (const auto& d : optionNames(typename Set::diffusions{}))
                    for (const auto& f : optionNames(typename Set::frictions{})) out.push_back({k, v, d, f});
    };
    (add(Tag<Sets>{}), ...);
    return out;
}

//- The pair evaluator of the scene's options.
template<class Kernel, class Viscosity, class Diffusion>
FluidPair<Kernel, Viscosity, Diffusion> makePair(const SceneParameters& s)
{
    return FluidPair<Kernel, Viscosity, Diffusion>{Kernel(s.h()), Viscosity::fromScene(s), Diffusion::fromScene(s)};
}

//- "cpu<2D,gaussian,artificial,none,noFriction>": a back end's name() from its options.
template<int Dim, class Kernel, class Viscosity, class Diffusion, class Friction>
std::string instantiationName(const char* backend)
{
    return std::string(backend) + "<" + std::to_string(Dim) + "D," + Kernel::name + "," + Viscosity::name + ","
         + Diffusion::name + "," + Friction::name + ">";
}
} // namespace sphFoam
