#include "model/model_loader.h"

#include <gtest/gtest.h>

#include <string>

namespace tiplab {
namespace {

const std::string kModels = std::string(TIPLAB_SOURCE_DIR) + "/models/";

TEST(ModelLoader, BundledModelsLoad) {
  const ExcavatorModel paper = LoadModel(kModels + "paper_scale.yaml");
  // Table 2 masses: 9.11 + 16.94 + 7.07 + 1.69 + 0.19 kg, plus 2 x 0.02 kg of assumed linkage.
  EXPECT_NEAR(paper.totalMass(), 35.04, 1e-12);
  const ExcavatorModel full = LoadModel(kModels + "full_size.yaml");
  EXPECT_NEAR(full.boom.mass, 7226.51, 1e-12);
}

}  // namespace
}  // namespace tiplab
