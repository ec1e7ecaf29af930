# SPDX-License-Identifier: BSD-3-Clause
twinmcs_add_component(files SOURCES AtomicFile.cpp PUBLIC_DEPS ompl::ompl)
