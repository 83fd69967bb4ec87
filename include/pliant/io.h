// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `io` layer (link pliant::io).
#pragma once

#include <pliant/io/ini_file.h>
#include <pliant/io/scenario.h>
