// io/PvdScanner: .pvd parsing and its errors, and the tag scanner the .vtu fast path uses.
#include "io/PvdScanner.h"

#include <string>

#include <gtest/gtest.h>

#include "TestFiles.h"

namespace ptvr {
namespace {

using test::errorOf;

TEST(PvdParse, ReadsTimesAndFilesInOrder) {
  const auto steps = parsePvd(R"(<?xml version="1.0"?>
<!-- written by hand,
     over two lines -->
<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
  <Collection>
    <DataSet timestep="0" group="" part="0" file="a_0.vtu"/>
    <DataSet
       timestep='0.5' file="dir/a&amp;b.vtu" />
    <DataSet timestep="1e1" file="c.vtu"></DataSet>
  </Collection>
</VTKFile>
)", "x.pvd");
  ASSERT_EQ(steps.size(), 3u);
  EXPECT_EQ(steps[0].path, "a_0.vtu");
  EXPECT_EQ(steps[0].line, 6);
  EXPECT_DOUBLE_EQ(steps[1].time, 0.5);
  EXPECT_EQ(steps[1].path, "dir/a&b.vtu");
  EXPECT_EQ(steps[1].line, 7);
  EXPECT_DOUBLE_EQ(steps[2].time, 10.0);
}

TEST(PvdParse, ErrorsNameTheFileAndLine) {
  const std::string head = "<VTKFile type=\"Collection\">\n<Collection>\n";
  auto parse = [](const std::string& text) { return errorOf([&] { parsePvd(text, "bad.pvd"); }); };
  EXPECT_EQ(parse(head + "<DataSet timestep=\"0\"/>\n</Collection></VTKFile>"),
            "pvd: bad.pvd: line 3: <DataSet> has no 'file' attribute");
  EXPECT_EQ(parse(head + "<DataSet timestep=\"x1\" file=\"a.vtu\"/>\n</Collection></VTKFile>"),
            "pvd: bad.pvd: line 3: timestep 'x1' is not a finite number");
  EXPECT_EQ(parse(head + "<DataSet timestep=\"1\" file=\"a.vtu\"/>\n\n<DataSet timestep=\"1\" file=\"b.vtu\"/>"
                         "</Collection></VTKFile>"),
            "pvd: bad.pvd: line 5: timestep 1 appears twice (also line 3); multi-part collections are "
            "not supported");
  EXPECT_EQ(parse(head + "<DataSet timestep=\"1\" file=\"a.vtu\"/>\n"),
            "pvd: bad.pvd: line 2: <Collection> is never closed");
  EXPECT_EQ(parse(head + "<DataSet file=\"a.vtu\n"), "pvd: bad.pvd: line 3: the value of attribute 'file' of "
                                                      "<DataSet> is not terminated");
  EXPECT_EQ(parse(head + "</VTKFile>"), "pvd: bad.pvd: line 3: </VTKFile> closes <Collection> of line 2");
  EXPECT_EQ(parse("<VTKFile type=\"UnstructuredGrid\">\n</VTKFile>"),
            "pvd: bad.pvd: line 1: <VTKFile> has type 'UnstructuredGrid', expected 'Collection' (is this a "
            ".pvd file?)");
  EXPECT_EQ(parse(head + "</Collection></VTKFile>"), "pvd: bad.pvd: the collection lists no <DataSet>");
  EXPECT_EQ(parse(head + "<!-- never closed\n"), "pvd: bad.pvd: line 3: an unterminated comment <!--");
  EXPECT_EQ(parse(head + "<DataSet file=a.vtu/>"),
            "pvd: bad.pvd: line 3: the value of attribute 'file' of <DataSet> is not quoted");
  EXPECT_EQ(parse(""), "pvd: bad.pvd: no <VTKFile type=\"Collection\"> element");
  EXPECT_EQ(parse(head + "<DataSet timestep=\"2\" file=\"a.vtu\"/><DataSet timestep=\"1\" file=\"b.vtu\"/>"),
            "pvd: bad.pvd: line 3: timestep 1 comes after 2; list the steps in increasing time");
}

TEST(PvdScanner, TagsCarryTheirLineAndDecodedAttributes) {
  const std::string text = "<?xml version=\"1.0\"?>\n<A x='1 &lt; 2'\n   y=\"&#65;\">\n<!-- <B/> -->\n<C/></A>";
  io::PvdScanner scan(text, "t.xml");
  io::XmlTag tag;
  ASSERT_TRUE(scan.next(tag));
  EXPECT_EQ(tag.name, "A");
  EXPECT_EQ(tag.line, 2);
  EXPECT_EQ(tag.attributes.at("x"), "1 < 2");
  EXPECT_EQ(tag.attributes.at("y"), "A");
  ASSERT_TRUE(scan.next(tag));
  EXPECT_EQ(tag.name, "C");
  EXPECT_EQ(tag.line, 5);
  EXPECT_TRUE(tag.selfClosing);
  ASSERT_TRUE(scan.next(tag));
  EXPECT_TRUE(tag.closing);
  EXPECT_FALSE(scan.next(tag));
  EXPECT_EQ(errorOf([] {
              const std::string bad = "<A x=\"&nope;\"/>";
              io::PvdScanner s(bad, "bad.xml");
              io::XmlTag t;
              s.next(t);
            }),
            "pvd: bad.xml: line 1: unknown entity '&nope;'");
}

}  // namespace
}  // namespace ptvr
