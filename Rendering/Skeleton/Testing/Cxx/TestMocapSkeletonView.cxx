// The skeleton and key-pose views: scene kernels, and images of CMU 01_01 against baselines.
#include "MocapSkeletonKernels.h"
#include "MocapSkeletonScene.h"
#include "MocapTestImage.h"
#include "MocapTestSupport.h"
#include "vtkMocapKeyPoseView.h"
#include "vtkMocapSkeleton.h"
#include "vtkMocapSkeletonView.h"
#include "vtkMocapTake.h"

#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#ifdef MOCAP_HAVE_BVH
#include "vtkMocapBVHReader.h"
#include "vtkMocapKeyFrames.h"
#include "vtkMocapMotionIndex.h"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
// Mean colour difference per pixel (vtkImageDifference) a re-render may show; a different
// pose of the same take is far above it (asserted below).
constexpr double Threshold = 10.0;
} // namespace

TEST(SkeletonScene, UpVectorAndFacing)
{
  EXPECT_EQ(mocap::scene::UpVector("Z"), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(mocap::scene::UpVector("-Y"), Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(mocap::scene::UpVector(""), Eigen::Vector3d(0, 1, 0));
  // Y up, the left hand at +X and the right at -X: the body faces +Z.
  const double points[] = { 0, 1, 0, 1, 1.5, 0, -1, 1.5, 0 };
  const std::uint8_t sides[] = { mocap::skeleton::Centre, mocap::skeleton::Left,
    mocap::skeleton::Right };
  Eigen::Vector3d facing;
  ASSERT_TRUE(mocap::scene::FacingDirection(points, sides, nullptr, 3,
    Eigen::Vector3d::UnitY(), facing));
  EXPECT_NEAR(facing.z(), 1.0, 1e-12);
  // With Z up and the left at +Y, the body faces +X.
  const double zUp[] = { 0, 0, 1, 0, 1, 1.5, 0, -1, 1.5 };
  ASSERT_TRUE(
    mocap::scene::FacingDirection(zUp, sides, nullptr, 3, Eigen::Vector3d::UnitZ(), facing));
  EXPECT_NEAR(facing.x(), 1.0, 1e-12);
  const std::uint8_t oneSide[] = { 0, 1, 1 };
  EXPECT_FALSE(mocap::scene::FacingDirection(points, oneSide, nullptr, 3,
    Eigen::Vector3d::UnitY(), facing));
}

TEST(SkeletonScene, MainDirectionOfAWalk)
{
  // A walk along +X with a sway in Z (Y up): 101 points, x from 0 to 10.
  std::vector<double> path;
  for (int i = 0; i <= 100; ++i)
  {
    path.insert(path.end(), { 0.1 * i, 1.0, 0.2 * std::sin(0.5 * i) });
  }
  Eigen::Vector3d direction;
  double extent = 0;
  ASSERT_TRUE(mocap::scene::MainDirection(path.data(), 101, 3, nullptr, 0,
    Eigen::Vector3d::UnitY(), direction, extent));
  EXPECT_NEAR(std::abs(direction.x()), 1.0, 1e-3);
  EXPECT_NEAR(extent, 10.0, 1e-2);
  EXPECT_DOUBLE_EQ(mocap::scene::NiceStep(100.0, 10), 10.0);
  EXPECT_DOUBLE_EQ(mocap::scene::NiceStep(37.0, 12), 2.0);
  EXPECT_DOUBLE_EQ(mocap::scene::NiceStep(0.6, 12), 0.05);
}

TEST(SkeletonScene, CameraPresets)
{
  const Eigen::Vector3d up = Eigen::Vector3d::UnitY(), facing = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d toCamera, viewUp;
  const double c = std::cos(15.0 * M_PI / 180.0), s = std::sin(15.0 * M_PI / 180.0);
  mocap::scene::CameraFrame(mocap::scene::Front, up, facing, facing, false, toCamera, viewUp);
  EXPECT_NEAR(toCamera.z(), c, 1e-12); // in front, 15 degrees above the horizon
  EXPECT_NEAR(toCamera.y(), s, 1e-12);
  mocap::scene::CameraFrame(mocap::scene::Side, up, facing, facing, false, toCamera, viewUp);
  // The body's right is facing x up = Z x Y = -X.
  EXPECT_NEAR(toCamera.x(), -c, 1e-12);
  mocap::scene::CameraFrame(mocap::scene::Top, up, facing, facing, false, toCamera, viewUp);
  EXPECT_EQ(toCamera, up);
  EXPECT_EQ(viewUp, facing);
  // Walking along +X while facing +Z (a side step): Auto looks along Z, from the right side
  // of the body's... right half-space (toCamera . right >= 0).
  mocap::scene::CameraFrame(mocap::scene::Auto, up, facing, Eigen::Vector3d::UnitX(), true,
    toCamera, viewUp);
  EXPECT_NEAR(std::abs(toCamera.z()), c, 1e-12);
  // Standing still: from the front right, half way between front (+Z) and right (-X).
  mocap::scene::CameraFrame(mocap::scene::Auto, up, facing, facing, false, toCamera, viewUp);
  EXPECT_NEAR(toCamera.z(), c * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(toCamera.x(), -c * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(toCamera.y(), s, 1e-12);
}

#ifdef MOCAP_HAVE_BVH
TEST(SkeletonView, CMU0101FromTheSideAgainstTheBaseline)
{
  MOCAP_DISPLAY_OR_SKIP();
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkMocapSkeletonView> view;
  view->FitToTake(reader->GetOutput());
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  view->AddToRenderer(renderer);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(400, 400);
  window->AddRenderer(renderer);
  auto render = [&](double t) {
    skeleton->UpdateTimeStep(t);
    view->SetSkeleton(skeleton->GetOutput());
    view->Update();
    view->PlaceCamera(renderer, mocap::scene::Front, nullptr);
    return mocap::testing::Capture(window);
  };
  // Frame 0 (close to a T-pose) from the front: the facing direction is found.
  auto tPose = render(0.0);
  double facing[3];
  ASSERT_TRUE(view->GetFacing(facing));
  const double error = mocap::testing::CompareWithBaseline(
    tPose, MOCAP_BASELINE_DIR "/SkeletonView_0101_front.png", "SkeletonView_0101_front");
  EXPECT_GE(error, 0.0) << "baseline missing or of another size";
  EXPECT_LT(error, Threshold);
  // The pose 10 s later is another picture: the comparison can fail.
  auto later = render(10.0);
  const double other = mocap::testing::CompareWithBaseline(
    later, MOCAP_BASELINE_DIR "/SkeletonView_0101_front.png", "SkeletonView_0101_at_10s");
  EXPECT_GT(other, 3 * Threshold);
}

TEST(KeyPoseView, CMU0101KeyFramesAgainstTheBaseline)
{
  MOCAP_DISPLAY_OR_SKIP();
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputConnection(reader->GetOutputPort());
  vtkNew<vtkMocapKeyFrames> keys;
  keys->SetInputConnection(index->GetOutputPort());
  keys->Update();
  vtkNew<vtkMocapKeyPoseView> poses;
  poses->SetTake(reader->GetOutput());
  poses->SetTimesFromKeyFrames(keys->GetOutput(), 6, true);
  ASSERT_EQ(poses->GetNumberOfTimes(), 6);
  EXPECT_DOUBLE_EQ(poses->GetTime(0), 0.0);
  EXPECT_NEAR(poses->GetTime(5), 2751 / 120.0, 1e-6);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(900, 260);
  const double all[4] = { 0, 0, 1, 1 };
  poses->Build(window, all);
  ASSERT_NE(poses->GetRenderer(5), nullptr);
  auto image = mocap::testing::Capture(window);
  const double error = mocap::testing::CompareWithBaseline(
    image, MOCAP_BASELINE_DIR "/KeyPoseView_0101_auto.png", "KeyPoseView_0101_auto");
  EXPECT_GE(error, 0.0) << "baseline missing or of another size";
  EXPECT_LT(error, Threshold);
  poses->SetCameraPreset(vtkMocapKeyPoseView::Top);
  poses->Build(window, all);
  const double top = mocap::testing::CompareWithBaseline(mocap::testing::Capture(window),
    MOCAP_BASELINE_DIR "/KeyPoseView_0101_auto.png", "KeyPoseView_0101_top");
  EXPECT_GT(top, 3 * Threshold);
}

// Counts the pixels of an RGB image between columns x0 and x1 that are skeleton colours
// (clearly orange or blue: not the white background, the grey grid or the dark labels).
int SkeletonPixels(vtkImageData* image, int x0, int x1)
{
  int dims[3];
  image->GetDimensions(dims);
  int count = 0;
  for (int y = 0; y < dims[1]; ++y)
  {
    for (int x = x0; x < x1; ++x)
    {
      const auto* p = static_cast<unsigned char*>(image->GetScalarPointer(x, y, 0));
      const int spread = std::max({ p[0], p[1], p[2] }) - std::min({ p[0], p[1], p[2] });
      count += spread > 80 ? 1 : 0;
    }
  }
  return count;
}

// A take whose body is not seen at first (walking2.c3d: every joint missing before 1.55 s)
// used to give an empty strip: the first pose had no camera and every pose copied it.
TEST(KeyPoseView, FirstPoseWithNoJointSeen)
{
  MOCAP_DISPLAY_OR_SKIP();
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkNew<vtkPolyData> take;
  take->DeepCopy(reader->GetOutput());
  const int joints = vtkMocapTake::GetNumberOfJoints(take);
  vtkDataArray* valid = take->GetPointData()->GetArray("Valid");
  ASSERT_NE(valid, nullptr);
  for (vtkIdType i = 0; i < 240 * joints; ++i) // frames 0-239 (2 s at 120 Hz): none seen
  {
    valid->SetTuple1(i, 0);
  }
  for (vtkIdType i = (2752 - 120) * joints; i < 2752 * joints; ++i) // the last second too
  {
    valid->SetTuple1(i, 0);
  }
  vtkNew<vtkMocapMotionIndex> index;
  index->SetInputData(take);
  vtkNew<vtkMocapKeyFrames> keys;
  keys->SetInputConnection(index->GetOutputPort());
  keys->Update();
  vtkNew<vtkMocapKeyPoseView> poses;
  poses->SetTake(take);
  // The ends are the first and last frames the body is seen in.
  poses->SetTimesFromKeyFrames(keys->GetOutput(), 4, true);
  ASSERT_EQ(poses->GetNumberOfTimes(), 4);
  EXPECT_NEAR(poses->GetTime(0), 240 / 120.0, 1e-9);
  EXPECT_NEAR(poses->GetTime(3), (2752 - 121) / 120.0, 1e-9);
  // Explicit times: the first has no joint, the second has.
  poses->RemoveAllTimes();
  poses->AddTime(0.5);
  poses->AddTime(10.0);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(600, 300);
  const double all[4] = { 0, 0, 1, 1 };
  poses->Build(window, all);
  ASSERT_NE(poses->GetRenderer(1), nullptr);
  vtkCamera* seen = poses->GetRenderer(1)->GetActiveCamera();
  vtkCamera* empty = poses->GetRenderer(0)->GetActiveCamera();
  EXPECT_TRUE(seen->GetParallelProjection());
  EXPECT_TRUE(empty->GetParallelProjection());
  EXPECT_DOUBLE_EQ(seen->GetParallelScale(), empty->GetParallelScale());
  auto image = mocap::testing::Capture(window);
  mocap::testing::CompareWithBaseline(image, "", "KeyPoseView_first_pose_unseen");
  // The pose at 10 s is drawn (hundreds of orange and blue pixels); the empty panel has none.
  EXPECT_GT(SkeletonPixels(image, 300, 600), 300);
  EXPECT_EQ(SkeletonPixels(image, 0, 300), 0);
}

// Narrow panels and a pose wider than tall (CMU 01_01 starts near a T-pose; seen from the
// front): the strip's one scale fits every pose whole, so no skeleton pixel touches a panel's
// left or right edge (the scale was the body's height alone, and the arms were cut).
TEST(KeyPoseView, WidePosesFitTheirPanels)
{
  MOCAP_DISPLAY_OR_SKIP();
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkNew<vtkMocapKeyPoseView> poses;
  poses->SetTake(reader->GetOutput());
  poses->SetCameraPreset(vtkMocapKeyPoseView::Front);
  for (double t : { 0.0, 0.02, 0.04, 0.06 })
  {
    poses->AddTime(t);
  }
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(400, 300); // panels of 100 x 300 pixels
  const double all[4] = { 0, 0, 1, 1 };
  poses->Build(window, all);
  auto image = mocap::testing::Capture(window);
  mocap::testing::CompareWithBaseline(image, "", "KeyPoseView_wide_poses");
  for (int panel = 0; panel < 4; ++panel)
  {
    EXPECT_GT(SkeletonPixels(image, 100 * panel, 100 * panel + 100), 100) << panel;
    EXPECT_EQ(SkeletonPixels(image, 100 * panel, 100 * panel + 2), 0) << panel;
    EXPECT_EQ(SkeletonPixels(image, 100 * panel + 98, 100 * panel + 100), 0) << panel;
  }
}
#endif
