// The public unilight API the viewer uses. TEMPORARY switch: until branch `lib` lands the
// contract's headers, api_shim.h provides their names.
#pragma once

#if __has_include(<unilight/technique.h>)
#include <unilight/unilight.h>
#include <unilight/device_context.h>
#include <unilight/technique.h>
#else
#include "api_shim.h"
#endif
