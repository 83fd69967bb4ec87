// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// PLIANT_ALWAYS_INLINE: force-inlined on GCC/Clang (so a kernel template inlined into a
/// function with a `target` attribute is compiled for that target), plain `inline` elsewhere.
/// Not API.
/// @cond internal
#pragma once

#if defined(__GNUC__)
#define PLIANT_ALWAYS_INLINE __attribute__((always_inline)) inline
#elif defined(_MSC_VER)
#define PLIANT_ALWAYS_INLINE __forceinline
#else
#define PLIANT_ALWAYS_INLINE inline
#endif

/// @endcond
