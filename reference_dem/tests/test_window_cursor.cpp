// The window's walk of the top wall (force::WindowCursor, src/pass_data.hpp;
// docs/design.md §10). A block whose first row is `row` touches slots up to
// row + span - 1 (LoadWindow::span), so every slot of the wall there must
// have taken its step before the block reads it, and once only. The force
// pass alone cannot show an off-by-one here: the pair that sets the span is
// one pair of the whole list, and in a bed it is seldom a wall's contact.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "../src/pass_data.hpp"

namespace rdem::test {
namespace {

#if RDEM_RECORD_SIMD
// Slots 0..63, every third one the top wall's. The far particles are
// spread as a strip's edge spreads them, and a wall's far slot moves at the
// start and never again: a second move would put it 1.0 on in x, not 0.5.
struct WallSlots {
  static constexpr std::int64_t kN = 64, kSpan = 9;
  std::vector<std::int32_t> far{21, 22, 30, 48, 50, 51, 54, 57, 60, 63, LoadWindow::kFarEnd};
  static constexpr double kDt = 0.25, kVx = 2.0;  // a step moves a wall slot by 0.5 in x, exactly
  std::vector<PosRad> pos = std::vector<PosRad>(kN);
  std::vector<Motion> mot = std::vector<Motion>(kN);
  std::vector<Load> loads = std::vector<Load>(kN);  // zero: the walls' inverse masses are 0
  std::vector<std::uint8_t> group = std::vector<std::uint8_t>(kN, detail::kFree);
  WallSlots() {
    for (std::int64_t s = 0; s < kN; s += 3) group[static_cast<std::size_t>(s)] = detail::kTop;
  }
  force::PassData data() {
    return force::PassData{.pos = pos.data(),
                           .mot = mot.data(),
                           .mat = nullptr,
                           .coef = nullptr,
                           .mu = nullptr,
                           .nmat = 0,
                           .ent = nullptr,
                           .shear_in = nullptr,
                           .shear_out = nullptr,
                           .normal_in = nullptr,
                           .normal_out = nullptr,
                           .loads = loads.data(),
                           .ring = nullptr,
                           .ring_mask = 0,
                           .ring_slots = 0,
                           .far = nullptr,
                           .far_slots = far.data(),
                           .far_count = static_cast<std::int64_t>(far.size()) - 1,
                           .far_index = nullptr,
                           .far_reads = nullptr,
                           .inverse = nullptr,
                           .box = detail::Periodic(Config{}),
                           .n = kN,
                           .reach = -1,
                           .group = group.data(),
                           .dt = kDt,
                           .ahead = false,
                           .top = true,
                           .top_vx = kVx,
                           .top_vy = 0.0,
                           .span = kSpan};
  }
  [[nodiscard]] bool is_far(std::int64_t s) const { return std::find(far.begin(), far.end(), s) != far.end(); }
  // Each of the wall's slots has moved once if it is far or s < reached,
  // else not at all.
  void expect(std::int64_t reached, std::int64_t row) const {
    for (std::int64_t s = 0; s < kN; ++s) {
      if (group[static_cast<std::size_t>(s)] != detail::kTop) continue;
      EXPECT_EQ(pos[static_cast<std::size_t>(s)].x, is_far(s) || s < reached ? kDt * kVx : 0.0)
          << "the top wall's slot " << s << " before the block from row " << row;
    }
  }
};

TEST(WindowCursor, MovesTheTopWallJustAsFarAsABlockReaches) {
  WallSlots w;
  const force::PassData d = w.data();
  force::WindowCursor cursor;
  force::Ahead next;
  cursor.start(d, 0, next);
  w.expect(WallSlots::kSpan, 0);
  // Rows that reach a wall slot's edge exactly (3 + 9 = 12), repeat a row,
  // reach far slots and pass them, and reach the last slot.
  for (const std::int64_t row : {3, 3, 4, 12, 13, 20, 38, 39, 40, 55, 63}) {
    cursor.reach(d, row);
    w.expect(std::min(row + WallSlots::kSpan, WallSlots::kN), row);
  }
}
#else
TEST(WindowCursor, MovesTheTopWallJustAsFarAsABlockReaches) {
  GTEST_SKIP() << "the window moves the top wall in the vector build only";
}
#endif

}  // namespace
}  // namespace rdem::test
