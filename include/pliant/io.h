// SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header of the `io` layer (link pliant::io).
#pragma once

#include <pliant/io/atomic_file.h>
#include <pliant/io/benchmark_config.h>
#include <pliant/io/benchmark_log.h>
#include <pliant/io/calibration_samples.h>
#include <pliant/io/demonstration_file.h>  // issue 12
#include <pliant/io/file_error.h>
#include <pliant/io/grid_file.h>
#include <pliant/io/ini_file.h>
#include <pliant/io/mesh_loader.h>
#include <pliant/io/probe_task_section.h>
#include <pliant/io/robot_loader.h>
#include <pliant/io/robot_scenario.h>
#include <pliant/io/scenario.h>
#include <pliant/io/scenario_assets.h>
#include <pliant/io/scenario_simulation.h>
#include <pliant/io/sensitivity_ensemble_file.h>
#include <pliant/io/velocity_samples.h>
