#pragma once
// TickSink, TickRecorder and TickTee live in record/tick_sink.hpp (below sim, so
// that a rig controller process streams its rows without the simulator).
#include "ehagp/record/tick_sink.hpp"
