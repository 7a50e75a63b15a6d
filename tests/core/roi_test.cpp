#include "binpick/core/roi.hpp"

#include <stdexcept>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace binpick {
namespace {

TEST(Roi, WholeImageCoversEveryPixel) {
  const cv::Mat1b mask = make_roi_mask(RegionOfInterest::whole_image(), 64, 48);
  EXPECT_EQ(cv::countNonZero(mask), 64 * 48);
}

TEST(Roi, RectangleCoversItsArea) {
  const cv::Mat1b mask = make_roi_mask(RegionOfInterest::rectangle(10, 20, 50, 40), 64, 48);
  EXPECT_NEAR(cv::countNonZero(mask), 41 * 21, 41 + 21);  // edges may go either way
  EXPECT_EQ(mask(30, 30), 255);
  EXPECT_EQ(mask(5, 5), 0);
}

TEST(Roi, TriangleCoversHalfItsBox) {
  const RegionOfInterest tri{{{0, 0}, {99, 0}, {0, 99}}};
  const cv::Mat1b mask = make_roi_mask(tri, 100, 100);
  EXPECT_NEAR(cv::countNonZero(mask), 5000, 150);
}

TEST(Roi, ValidateRejectsBadPolygons) {
  EXPECT_THROW((RegionOfInterest{{{0, 0}, {1, 1}}}).validate(64, 48), std::invalid_argument);
  EXPECT_THROW(RegionOfInterest::rectangle(100, 100, 200, 200).validate(64, 48), std::invalid_argument);
  EXPECT_THROW(RegionOfInterest::rectangle(0, 0, std::nan(""), 10).validate(64, 48), std::invalid_argument);
  EXPECT_NO_THROW(RegionOfInterest::rectangle(-10, -10, 10, 10).validate(64, 48));
}

TEST(Roi, AMaskAloneIsItsNonZeroPixels) {
  RegionOfInterest roi;
  roi.mask = cv::Mat1b(48, 64, uchar{0});
  roi.mask(10, 20) = 1;
  roi.mask(30, 40) = 7;
  EXPECT_FALSE(roi.is_whole_image());
  const cv::Mat1b mask = make_roi_mask(roi, 64, 48);
  EXPECT_EQ(cv::countNonZero(mask), 2);
  EXPECT_EQ(mask(10, 20), 255);
  EXPECT_EQ(mask(30, 40), 255);
  EXPECT_NO_THROW(roi.validate(64, 48));
}

TEST(Roi, AMaskAndAPolygonMeanWhereBothAre) {
  RegionOfInterest roi = RegionOfInterest::rectangle(10, 10, 29, 29);
  roi.mask = cv::Mat1b(48, 64, uchar{0});
  roi.mask(cv::Rect(20, 0, 44, 48)).setTo(1);  // the right part of the image
  const cv::Mat1b mask = make_roi_mask(roi, 64, 48);
  EXPECT_EQ(mask(15, 25), 255);  // in both
  EXPECT_EQ(mask(15, 15), 0);    // in the rectangle only
  EXPECT_EQ(mask(40, 40), 0);    // in the mask only
  EXPECT_NEAR(cv::countNonZero(mask), 10 * 20, 20 + 10);
}

TEST(Roi, AMaskOfAnotherSizeOrWithNothingInsideIsRefused) {
  RegionOfInterest roi;
  roi.mask = cv::Mat1b(48, 63, uchar{1});
  try {
    roi.validate(64, 48);
    ADD_FAILURE() << "a 63 px wide mask passed for a 64 px image";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("63 x 48"), std::string::npos) << e.what();
  }
  RegionOfInterest apart = RegionOfInterest::rectangle(0, 0, 10, 10);
  apart.mask = cv::Mat1b(48, 64, uchar{0});
  apart.mask(40, 60) = 1;
  EXPECT_THROW(apart.validate(64, 48), std::invalid_argument);  // they do not overlap
}

}  // namespace
}  // namespace binpick
