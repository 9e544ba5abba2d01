# SPDX-License-Identifier: BSD-2-Clause
# The impact set-up (src/impact/setup/): droplet shapes.
impactsph_test(test_shape test_shape.cpp NP 1)
