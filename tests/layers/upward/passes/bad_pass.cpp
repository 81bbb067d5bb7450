// A pass that reaches up into the orchestration layer: CheckLayers.cmake must reject it.
#include "passes/pass_frame.h"
#include "render/renderer.h"
