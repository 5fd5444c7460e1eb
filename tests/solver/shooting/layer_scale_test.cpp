// LayerRecord::kernel_scale: the scale EnergyConservation gave a layer's meshes, which a partial
// re-shoot applies to the patches it recomputes (or, unknown, makes the layer re-shoot whole).
#include <gtest/gtest.h>

#include "solver/shooting/im_state.hpp"

namespace imrad {
namespace {

TEST(LayerScale, OneBeforeAnyShot) {
  EXPECT_EQ(LayerRecord{}.kernel_scale(), 1.0);
}

TEST(LayerScale, AWholeShotAndADeltaShotWeighByWhatTheyReceived) {
  LayerRecord layer;
  layer.raw_received_lm = 1000.0;  // a whole shot rescaled by 1.02
  layer.received_lm = 1020.0;
  layer.abs_raw_received_lm = 1000.0;
  EXPECT_DOUBLE_EQ(layer.kernel_scale(), 1.02);
  layer.raw_received_lm += 100.0;  // a delta shot rescaled by 1.10
  layer.received_lm += 110.0;
  layer.abs_raw_received_lm += 100.0;
  EXPECT_DOUBLE_EQ(layer.kernel_scale(), 1130.0 / 1100.0);
  // A scaling change (a reflectance) scales the meshes and what they received: the same scale.
  layer.scale_received(1.4);
  EXPECT_DOUBLE_EQ(layer.kernel_scale(), 1130.0 / 1100.0);
}

TEST(LayerScale, UnknownForDeltasThatNearlyCancelOrARescaleBeyondAShotsReach) {
  LayerRecord cancelling;
  cancelling.raw_received_lm = 1000.0 - 700.0;  // a whole shot, then a delta of −700 lm
  cancelling.received_lm = 1020.0 - 770.0;
  cancelling.abs_raw_received_lm = 1700.0;
  EXPECT_EQ(cancelling.kernel_scale(), 0.0);
  LayerRecord far;
  far.raw_received_lm = 1000.0;
  far.received_lm = 1150.0;  // 15%: twice the 5% a whole shot may be rescaled by, and more
  far.abs_raw_received_lm = 1000.0;
  EXPECT_EQ(far.kernel_scale(0.05), 0.0);
  EXPECT_DOUBLE_EQ(far.kernel_scale(0.1), 1.15);
}

}  // namespace
}  // namespace imrad
