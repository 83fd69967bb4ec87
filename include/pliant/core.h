// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `core` layer.
#pragma once

#include <pliant/core/error.h>
#include <pliant/core/number_parser.h>
#include <pliant/core/parallel_for.h>
#include <pliant/core/random.h>
