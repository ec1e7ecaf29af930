// SPDX-License-Identifier: BSD-3-Clause
// The translation unit that the precompiled headers of cmake/TwinmcsPrecompiled.cmake are made with.
