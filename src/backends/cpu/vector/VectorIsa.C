// The instruction set of the vector pair loop: what the processor runs, or
// what SPHFOAM_CPU_VECTOR asks for; and the registered loops by pair type.
#include "VectorPairs.H"

#include "error/error.H"

#include <cstdlib>
#include <unordered_map>

namespace sphFoam
{
namespace detail
{
#if SPHFOAM_CPU_VECTOR_LOOP
void registerAvx2(void* table, void (*add)(void*, std::type_index, AnyVectorPairs));
void registerAvx512(void* table, void (*add)(void*, std::type_index, AnyVectorPairs));
#else
// A double or non-x86 build: no vector loop (the scalar one runs).
void registerAvx2(void*, void (*)(void*, std::type_index, AnyVectorPairs)) {}
void registerAvx512(void*, void (*)(void*, std::type_index, AnyVectorPairs)) {}
#endif

namespace
{
using Table = std::unordered_map<std::type_index, AnyVectorPairs>;

void addEntry(void* table, std::type_index pair, AnyVectorPairs fn)
{
    static_cast<Table*>(table)->emplace(pair, fn);
}

const Table& tableOf(VectorIsa isa)
{
    static const Table avx2 = [] { Table t; registerAvx2(&t, addEntry); return t; }();
    static const Table avx512 = [] { Table t; registerAvx512(&t, addEntry); return t; }();
    static const Table none;
    return isa == VectorIsa::avx2 ? avx2 : (isa == VectorIsa::avx512 ? avx512 : none);
}
} // namespace

AnyVectorPairs findVectorPairs(VectorIsa isa, std::type_index pair)
{
    const Table& t = tableOf(isa);
    const auto it = t.find(pair);
    return it == t.end() ? nullptr : it->second;
}
} // namespace detail

std::string vectorIsaName(VectorIsa isa)
{
    return isa == VectorIsa::avx2 ? "avx2" : (isa == VectorIsa::avx512 ? "avx512" : "off");
}

int vectorLanes(VectorIsa isa)
{
    return isa == VectorIsa::avx2 ? 8 : (isa == VectorIsa::avx512 ? 16 : 1);
}

namespace
{
#if SPHFOAM_CPU_VECTOR_LOOP
bool runsAvx512()
{
    // x86-64-v4: AVX-512 F, BW, CD, DQ, VL.
    return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw")
        && __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq")
        && __builtin_cpu_supports("avx512vl");
}

bool runsAvx2() { return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"); }
#else
bool runsAvx512() { return false; }   // no vector loop compiled
bool runsAvx2() { return false; }
#endif

} // namespace

VectorIsa chosenVectorIsa()
{
    static const VectorIsa chosen = []
    {
        const char* env = std::getenv("SPHFOAM_CPU_VECTOR");
        const std::string asked = env ? env : "";
        if (asked.empty()) return runsAvx512() ? VectorIsa::avx512 : (runsAvx2() ? VectorIsa::avx2 : VectorIsa::none);
        if (asked == "off") return VectorIsa::none;
        if (asked == "avx2" && runsAvx2()) return VectorIsa::avx2;
        if (asked == "avx512" && runsAvx512()) return VectorIsa::avx512;
        if (asked == "avx2" || asked == "avx512")
            throw FatalError("SPHFOAM_CPU_VECTOR=" + asked + ": this processor (or this build) does not run " + asked);
        throw FatalError("SPHFOAM_CPU_VECTOR=" + asked + ": expected off, avx2 or avx512 (unset: the best this processor runs)");
    }();
    return chosen;
}
} // namespace sphFoam
