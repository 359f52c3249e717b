#pragma once
namespace tgf::test {
/// The seed's integration step (ch. 7 intro) that the behaviour tests fly at [s].
inline constexpr double kDt_s = 0.5;
}  // namespace tgf::test
