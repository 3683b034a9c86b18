// vtkMocapSkeleton on the corpus: CMU 01_01 (BVH) at its first and last frames.
#include "MocapTestRead.h"
#include "MocapTestSupport.h"
#include "vtkMocapBVHReader.h"
#include "vtkMocapSkeleton.h"
#include "vtkMocapTRCReader.h"

#include "vtkInformation.h"
#include "vtkPointData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

TEST(SkeletonCorpus, CMU0101FromTheReader)
{
  MOCAP_CORPUS_FILE_OR_SKIP(path, "assimp-BVH/01_01.bvh");
  vtkNew<vtkMocapBVHReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputConnection(reader->GetOutputPort());
  skeleton->PointNamesOn();
  skeleton->UpdateInformation();
  vtkInformation* info = skeleton->GetOutputInformation(0);
  // MANIFEST: 2752 frames at 120 Hz (Frame Time .0083333).
  ASSERT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 2752);
  const double* range = info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  EXPECT_NEAR(range[1], 2751 / 120.0, 2751 * 1e-7); // 22.925 s

  skeleton->UpdateTimeStep(range[0]);
  vtkPolyData* out = skeleton->GetOutput();
  // 31 joints + 7 End Sites; every non-root one is the child end of a bone.
  ASSERT_EQ(out->GetNumberOfPoints(), 38);
  EXPECT_EQ(out->GetNumberOfLines(), 37);
  double p[3];
  out->GetPoint(0, p); // MANIFEST: frame 0 root at 9.3722 17.8693 -17.3198
  EXPECT_NEAR(p[0], 9.3722, 1e-4);
  EXPECT_NEAR(p[1], 17.8693, 1e-4);
  EXPECT_NEAR(p[2], -17.3198, 1e-4);
  auto* head = vtkUnsignedCharArray::SafeDownCast(out->GetPointData()->GetArray("Head"));
  auto* names = vtkStringArray::SafeDownCast(out->GetPointData()->GetAbstractArray("JointName"));
  int heads = 0;
  for (vtkIdType j = 0; j < 38; ++j)
  {
    if (head->GetValue(j))
    {
      ++heads;
      EXPECT_EQ(names->GetValue(j), "Head");
    }
  }
  EXPECT_EQ(heads, 1);
  skeleton->UpdateTimeStep(range[1]);
  EXPECT_EQ(skeleton->GetLastFrame(), 2751);
}

TEST(SkeletonCorpus, TRCRowsKeepTheirOwnTimes)
{
  // MANIFEST: std_walking2_markers.trc, 126 rows at "250 Hz" that keep the times of rows
  // 0, 10, ..., 1240, 1248 of the original: 0, 0.04, ..., 4.96, 4.992 s.
  MOCAP_CORPUS_FILE_OR_SKIP(path, "opensim-core/OpenSim/Common/Test/std_walking2_markers.trc");
  vtkNew<vtkMocapTRCReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkMocapSkeleton> skeleton;
  skeleton->SetInputConnection(reader->GetOutputPort());
  mocap::testing::ExpectVTKMessages messages; // the reader warns about the off-grid times
  skeleton->UpdateInformation();
  vtkInformation* info = skeleton->GetOutputInformation(0);
  using SDDP = vtkStreamingDemandDrivenPipeline;
  ASSERT_EQ(info->Length(SDDP::TIME_STEPS()), 126);
  const double* steps = info->Get(SDDP::TIME_STEPS());
  EXPECT_NEAR(steps[1], 0.04, 1e-12);
  EXPECT_NEAR(steps[124], 4.96, 1e-12);
  const double* range = info->Get(SDDP::TIME_RANGE());
  EXPECT_NEAR(range[0], 0.0, 1e-12);
  EXPECT_NEAR(range[1], 4.992, 1e-12);
  skeleton->UpdateTimeStep(2.49); // row 62 holds time 2.48, row 63 2.52
  EXPECT_EQ(skeleton->GetLastFrame(), 62);
  EXPECT_NEAR(skeleton->GetOutput()->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()),
    2.48, 1e-12);
  EXPECT_EQ(skeleton->GetOutput()->GetNumberOfPoints(), 44);
}
