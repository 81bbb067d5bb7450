// Frame data that depends on a pass: CheckLayers.cmake must reject it.
#pragma once
#include "frame/settings.h"
#include "passes/scatter_pass.h"
