#pragma once
// SPALL_VECTOR_CLONES: the attribute of the hot vectorised loops (bond pass, rupture check), so
// that one portable binary runs them 8, 4 or 2 doubles wide (AVX-512, AVX2, SSE2), picked once at
// load time from the CPU (GCC function multiversioning, an ifunc). Every clone computes bitwise
// the same results: the lanes are independent (no reductions over doubles), sqrt and division are
// correctly rounded at every width, and the build forbids FMA contraction (-ffp-contract=off in
// CMakeLists.txt); tests/test_lattice_bonds.cpp checks the pass against scalar code.
#define SPALL_VECTOR_CLONES gnu::target_clones("avx512f", "avx2", "default")
