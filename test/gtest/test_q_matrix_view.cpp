// gtest of the rows a QMatrixView shows: the window's states first (by activation), topped up
// with the strongest rows; or the strongest only; bounded, deterministic, values row-major.
#include <gtest/gtest.h>

#include "bala/q_learner/q_matrix_view.h"

using namespace bala;

namespace {

QMatrix threeScenes() {
  QMatrix q;
  for (int c = 0; c < 3; ++c) q.addColumn();
  q.set(1, 0, 0.9f);   // strongest
  q.set(2, 1, 0.2f);
  q.set(2, 2, 0.7f);   // second strongest (max over columns)
  q.set(3, 0, 0.1f);   // weakest
  q.set(4, 1, 0.4f);
  return q;
}

}  // namespace

TEST(QMatrixView, StrongestRowsByTheirLargestValue) {
  const QMatrixRows rows = selectRows(threeScenes(), {}, 3, RowOrder::kStrongest);
  EXPECT_EQ(rows.ids, (std::vector<std::uint32_t>{1, 2, 4}));
  EXPECT_EQ(rows.columns, 3u);
  ASSERT_EQ(rows.values.size(), 9u);
  EXPECT_FLOAT_EQ(rows.values[1 * 3 + 2], 0.7f);  // (id 2, column 2)
  EXPECT_FLOAT_EQ(rows.values[1 * 3 + 0], 0.0f);
  EXPECT_EQ(rows.activations, (std::vector<float>{0.0f, 0.0f, 0.0f}));
}

TEST(QMatrixView, WindowStatesFirstThenTheStrongest) {
  // 3 is weak but active; 99 has no row (an unknown state): both come first, by activation.
  const std::vector<ActiveState> window = {{3, 0.5f}, {99, 0.8f}};
  const QMatrixRows rows = selectRows(threeScenes(), window, 4, RowOrder::kActiveFirst);
  EXPECT_EQ(rows.ids, (std::vector<std::uint32_t>{99, 3, 1, 2}));
  EXPECT_EQ(rows.activations, (std::vector<float>{0.8f, 0.5f, 0.0f, 0.0f}));
  EXPECT_FLOAT_EQ(rows.values[0], 0.0f);
  EXPECT_FLOAT_EQ(rows.values[1 * 3 + 0], 0.1f);
}

TEST(QMatrixView, BoundedAndEmptyMatrices) {
  EXPECT_EQ(selectRows(threeScenes(), {{3, 0.5f}, {1, 0.9f}}, 1, RowOrder::kActiveFirst).ids,
            (std::vector<std::uint32_t>{1}));
  EXPECT_TRUE(selectRows(threeScenes(), {}, 0, RowOrder::kStrongest).ids.empty());
  EXPECT_TRUE(selectRows(QMatrix(), {}, 10, RowOrder::kActiveFirst).ids.empty());
}

TEST(QMatrixView, RowOrderNames) {
  RowOrder order = RowOrder::kStrongest;
  EXPECT_TRUE(parseRowOrder("active", &order));
  EXPECT_EQ(order, RowOrder::kActiveFirst);
  EXPECT_TRUE(parseRowOrder("strongest", &order));
  EXPECT_EQ(order, RowOrder::kStrongest);
  EXPECT_FALSE(parseRowOrder("random", &order));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
