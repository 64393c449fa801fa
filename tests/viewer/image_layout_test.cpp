// Where the image sits in the window: the render area beside the panel, the image fitted into
// it with its aspect kept, and window points mapped to image pixels.
#include <gtest/gtest.h>

#include "view/image_layout.h"

namespace focal::view {

TEST(ImageLayout, FitsTheImageIntoTheAreaBesideThePanelCentred) {
  ImageLayout l;
  l.set_area({980.0, 600.0}, 380.0);
  EXPECT_EQ(l.area_size, glm::dvec2(600.0, 600.0));
  l.fit(200, 100); // wide: fills the width, centred vertically
  EXPECT_EQ(l.rect.size, glm::dvec2(600.0, 300.0));
  EXPECT_EQ(l.rect.origin, glm::dvec2(0.0, 150.0));
  l.fit(100, 200); // tall: fills the height, centred horizontally
  EXPECT_EQ(l.rect.size, glm::dvec2(300.0, 600.0));
  EXPECT_EQ(l.rect.origin, glm::dvec2(150.0, 0.0));
}

TEST(ImageLayout, WindowPointsMapToImagePixelsAndBack) {
  ImageLayout l;
  l.set_area({400.0, 300.0}, 0.0);
  l.fit(800, 600); // shown at half size
  EXPECT_EQ(l.rect.to_image({200.0, 150.0}, 800, 600), glm::dvec2(400.0, 300.0));
  EXPECT_EQ(l.rect.to_window({0.25, 0.5}), glm::dvec2(100.0, 150.0));
  EXPECT_TRUE(l.in_area({399.0, 0.0}));
  EXPECT_FALSE(l.in_area({400.0, 10.0}));
  EXPECT_FALSE(l.in_area({-1.0, 10.0}));
}

TEST(ImageLayout, TheAreaInFramebufferPixelsIsAtLeastSixteen) {
  ImageLayout l;
  l.set_area({300.0, 200.0}, 380.0); // the panel covers the window: a 1-unit area
  EXPECT_EQ(l.area_size, glm::dvec2(1.0, 200.0));
  EXPECT_EQ(l.area_pixels({2.0, 2.0}), glm::ivec2(16, 400));
}

} // namespace focal::view
