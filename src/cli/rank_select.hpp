#pragma once
/// The value at a rank of many floats, on all threads, without sorting them
/// or gathering them into one array.
#include <cstddef>
#include <span>
#include <vector>

namespace basso::cli {

/// The value std::nth_element would put at `rank` (0-based, ascending) of
/// the values of all `pieces` together; rank must be below their count and
/// no value NaN. Two counting passes over the values (by the upper and then
/// the lower 16 bits of an order-keeping integer key) instead of a serial
/// selection: at 2.2 M cells that was 20 ms on one thread, three times a job.
float value_at_rank(const std::vector<std::span<const float>>& pieces, std::size_t rank);

} // namespace basso::cli
