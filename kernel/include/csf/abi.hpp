#pragma once
// What a plugin and the kernel must agree on before any C++ object crosses between them.
#include <cstdint>

// Bump on any change to the descriptor, ComponentFactory, ComponentSpec, Component, Skill,
// Context, Blackboard or a model/ representation's layout.
#define CSF_ABI_VERSION 4u

// 'CSF-PLUG' in ASCII.
#define CSF_PLUGIN_MAGIC 0x4353462D504C5547ull

#define CSF_STRINGIFY_IMPL(x) #x
#define CSF_STRINGIFY(x) CSF_STRINGIFY_IMPL(x)

// Compiler family and major version, standard library and its ABI switches. Two binaries with
// the same tag can pass std::string, std::vector and vtables to each other.
#if defined(__clang__)
#define CSF_COMPILER_PART "clang-" CSF_STRINGIFY(__clang_major__)
#elif defined(__GNUC__)
#define CSF_COMPILER_PART "gcc-" CSF_STRINGIFY(__GNUC__)
#else
#define CSF_COMPILER_PART "unknown-compiler"
#endif

#if defined(_LIBCPP_VERSION)
#define CSF_STDLIB_PART "libc++-" CSF_STRINGIFY(_LIBCPP_ABI_VERSION)
#elif defined(__GLIBCXX__)
#if _GLIBCXX_USE_CXX11_ABI
#define CSF_STDLIB_PART "libstdc++-cxx11"
#else
#define CSF_STDLIB_PART "libstdc++-cow"
#endif
#else
#define CSF_STDLIB_PART "unknown-stdlib"
#endif

#if defined(_GLIBCXX_DEBUG)
#define CSF_DEBUG_PART "+debug-containers"
#else
#define CSF_DEBUG_PART ""
#endif

#define CSF_COMPILER_TAG CSF_COMPILER_PART "/" CSF_STDLIB_PART CSF_DEBUG_PART
