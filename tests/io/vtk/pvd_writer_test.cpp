#include "io/output/pvd_writer.hpp"

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <cstdlib>
#include <string>

#include "tests/io/temp_dir.hpp"

namespace imrad {
namespace {

TEST(PvdWriter, ParsesAsXmlCollectionListingEveryStep) {
  test::TempDir dir;
  const std::vector<PvdStep> steps = {{0.0, "steps/step_0000.vtm"},
                                      {0.1, "steps/step_0001.vtm"},
                                      {17.0, "steps/change <1> & more.vtm"}};
  const auto pvd = dir.path() / "solve.pvd";
  write_pvd(steps, pvd);
  EXPECT_EQ(test::list_dir(dir.path()), std::vector<std::string>{"solve.pvd"});

  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvd.c_str());
  ASSERT_EQ(parser->Parse(), 1);
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  EXPECT_STREQ(root->GetAttribute("version"), "0.1");
  ASSERT_EQ(root->GetNumberOfNestedElements(), 1);
  vtkXMLDataElement* collection = root->GetNestedElement(0);
  EXPECT_STREQ(collection->GetName(), "Collection");
  ASSERT_EQ(collection->GetNumberOfNestedElements(), static_cast<int>(steps.size()));
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* data_set = collection->GetNestedElement(i);
    const PvdStep& step = steps[static_cast<std::size_t>(i)];
    EXPECT_STREQ(data_set->GetName(), "DataSet");
    ASSERT_NE(data_set->GetAttribute("file"), nullptr);
    EXPECT_EQ(std::string(data_set->GetAttribute("file")), step.file);  // escaping undone
    EXPECT_STREQ(data_set->GetAttribute("part"), "0");
    // %.17g: the time read back is the same double.
    EXPECT_EQ(std::strtod(data_set->GetAttribute("timestep"), nullptr), step.time);
  }
}

TEST(PvdWriter, RewriteReplacesTheSeries) {
  test::TempDir dir;
  const auto pvd = dir.path() / "solve.pvd";
  write_pvd({{0.0, "a.vtm"}, {1.0, "b.vtm"}}, pvd);
  write_pvd({{0.0, "a.vtm"}}, pvd);
  const std::string text = test::read_text(pvd);
  EXPECT_NE(text.find("file=\"a.vtm\""), std::string::npos);
  EXPECT_EQ(text.find("b.vtm"), std::string::npos);
  EXPECT_EQ(test::list_dir(dir.path()), std::vector<std::string>{"solve.pvd"});
}

}  // namespace
}  // namespace imrad
