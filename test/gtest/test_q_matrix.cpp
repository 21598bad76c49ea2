// gtest of the Q matrix (q_matrix.h): columns that grow and shrink, sparse rows, the cosine
// scores with their column norms, and the row limit.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "bala/q_learner/q_matrix.h"

using namespace bala;

namespace {

TEST(QMatrix, ColumnsGrowAndShrinkRowsAreSparse) {
  QMatrix m;
  EXPECT_EQ(m.columns(), 0u);
  EXPECT_EQ(m.addColumn(), 0u);
  EXPECT_EQ(m.addColumn(), 1u);
  EXPECT_EQ(m.rows(), 0u);
  EXPECT_FLOAT_EQ(m.value(42, 1), 0.0f);  // no row: reads as zero without allocating
  EXPECT_EQ(m.rows(), 0u);
  ASSERT_TRUE(m.set(42, 1, 0.5f));
  EXPECT_EQ(m.rows(), 1u);
  EXPECT_EQ(m.addColumn(), 2u);  // new column: old rows read 0 there
  EXPECT_FLOAT_EQ(m.value(42, 2), 0.0f);
  ASSERT_TRUE(m.set(42, 2, 0.25f));
  m.removeColumn(1);
  EXPECT_EQ(m.columns(), 2u);
  EXPECT_FLOAT_EQ(m.value(42, 1), 0.25f);  // column 2 shifted to 1
  EXPECT_FALSE(m.set(42, 5, 0.1f));         // no such column
}

TEST(QMatrix, ScoresAreCosinesWithUnknownStatesDiluting) {
  QMatrix m;
  m.addColumn();
  m.set(1, 0, 1.0f);
  m.set(2, 0, 0.5f);
  const std::vector<float> s = m.scores({{1, 1.0f}, {2, 0.5f}, {3, 0.5f}});  // 3 has no row
  ASSERT_EQ(s.size(), 1u);
  const double dot = 1.0 * 1.0 + 0.5 * 0.5 + 0.5 * 0.0;
  EXPECT_NEAR(s[0], dot / std::sqrt((1.0 + 0.25 + 0.25) * (1.0 + 0.25)), 1e-6);
  EXPECT_NEAR(m.scores({{1, 1.0f}, {2, 0.5f}})[0], 1.0, 1e-6) << "the column's own pattern";
  EXPECT_FLOAT_EQ(m.scores({})[0], 0.0f) << "an empty window scores 0";
}

TEST(QMatrix, CosineScoresCompareThePatternAndTrackTheColumnNorms) {
  QMatrix m;
  m.addColumn();
  m.addColumn();
  m.set(1, 0, 1.0f);
  m.set(2, 0, 1.0f);  // column 0: words 1 and 2
  m.set(1, 1, 1.0f);
  m.set(2, 1, 1.0f);
  m.set(3, 1, 1.0f);
  m.set(4, 1, 1.0f);  // column 1: words 1 to 4
  EXPECT_NEAR(m.columnNorm2(1), 4.0, 1e-9);
  const std::vector<ActiveState> window = {{1, 1.0f}, {2, 1.0f}};
  // Column 1 holds all of window {1, 2}, and more: the cosine prefers the matching column 0.
  const std::vector<float> cosine = m.scores(window);
  EXPECT_NEAR(cosine[0], 1.0, 1e-6);
  EXPECT_NEAR(cosine[1], 2.0 / std::sqrt(2.0 * 4.0), 1e-6);
  m.set(4, 1, 0.0f);
  EXPECT_NEAR(m.columnNorm2(1), 3.0, 1e-9);
  m.removeColumn(0);
  EXPECT_NEAR(m.columnNorm2(0), 3.0, 1e-9);  // the norms shift with the columns
  EXPECT_EQ(m.idsInColumn(0).size(), 3u);
  m.addColumn();
  EXPECT_FLOAT_EQ(m.scores(window)[1], 0.0f);  // an all-zero column scores 0
}

TEST(QMatrix, RowLimitBoundsMemory) {
  QMatrix m(2);
  m.addColumn();
  EXPECT_TRUE(m.ensureRow(1));
  EXPECT_TRUE(m.ensureRow(2));
  EXPECT_FALSE(m.ensureRow(3));
  EXPECT_EQ(m.rows(), 2u);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
