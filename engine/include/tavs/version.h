// tavs version. A host compiles against these macros and passes TAVS_VERSION to tavs::createPass, which
// refuses a library whose major version differs or whose minor version is older than the header's.
#pragma once

#define TAVS_VERSION_MAJOR 0
#define TAVS_VERSION_MINOR 7
#define TAVS_VERSION_PATCH 0
#define TAVS_MAKE_VERSION(major, minor, patch) (((major) << 22) | ((minor) << 12) | (patch))
#define TAVS_VERSION TAVS_MAKE_VERSION(TAVS_VERSION_MAJOR, TAVS_VERSION_MINOR, TAVS_VERSION_PATCH)
