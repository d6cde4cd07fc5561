// The parameters of `--renderer hapt` (hapt/HaptParams.h): the declaration front ends are
// built from, its defaults (HaptConfig's own), and the parse of every declared value into
// HaptConfig. No GL: the parse runs before a renderer is made.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "core/Error.h"
#include "hapt/HaptParams.h"

using namespace ptvr;

namespace {

HaptConfig parsed(const std::string& key, const std::string& value) {
  RendererOptions o;
  o.params[key] = value;
  return haptConfig(o);
}

// The fields the parameters set, as text, to tell configurations apart.
std::string fields(const HaptConfig& c) {
  return std::to_string(int(c.interpolation)) + "/" + std::to_string(int(c.integration)) + "/" +
         std::to_string(int(c.cull)) + "/" + std::to_string(int(c.projection));
}

}  // namespace

TEST(HaptParamsTest, DeclaresInterpIntegrateCull) {
  EXPECT_EQ(paramKeys(haptParams()),
            (std::vector<std::string>{"interp", "integrate", "cull", "projection"}));
  EXPECT_EQ(findParam(haptParams(), "interp")->values, (std::vector<std::string>{"exact", "hapt"}));
  EXPECT_EQ(findParam(haptParams(), "integrate")->values,
            (std::vector<std::string>{"ppi", "table", "preint", "preint-whole", "linear"}));
  EXPECT_EQ(findParam(haptParams(), "cull")->values, (std::vector<std::string>{"on", "off"}));
  EXPECT_NO_THROW(checkDeclaration("hapt", haptParams()));
}

TEST(HaptParamsTest, DefaultsAreHaptConfigsOwn) {
  EXPECT_EQ(findParam(haptParams(), "interp")->defaultValue, "exact");
  EXPECT_EQ(findParam(haptParams(), "integrate")->defaultValue, "ppi");
  EXPECT_EQ(findParam(haptParams(), "cull")->defaultValue, "on");
  // Giving every default explicitly changes nothing.
  RendererOptions o;
  for (const auto& p : haptParams()) o.params[p.key] = p.defaultValue;
  EXPECT_EQ(fields(haptConfig(o)), fields(HaptConfig{}));
}

TEST(HaptParamsTest, EveryValueSetsItsOwnConfiguration) {
  EXPECT_EQ(parsed("interp", "hapt").interpolation, HaptInterpolation::Hapt);
  EXPECT_EQ(parsed("interp", "exact").interpolation, HaptInterpolation::Exact);
  EXPECT_EQ(parsed("integrate", "ppi").integration, HaptIntegration::Ppi);
  EXPECT_EQ(parsed("integrate", "table").integration, HaptIntegration::PsiTable);
  EXPECT_EQ(parsed("integrate", "preint").integration, HaptIntegration::Preint);
  EXPECT_EQ(parsed("integrate", "preint-whole").integration, HaptIntegration::PreintWhole);
  EXPECT_EQ(parsed("integrate", "linear").integration, HaptIntegration::Linear);
  EXPECT_TRUE(parsed("cull", "on").cull);
  EXPECT_FALSE(parsed("cull", "off").cull);
  EXPECT_EQ(parsed("projection", "gs").projection, HaptProjection::Gs);
  EXPECT_EQ(parsed("projection", "compute").projection, HaptProjection::Compute);
  EXPECT_EQ(parsed("projection", "cpu").projection, HaptProjection::Cpu);
  // Whatever values are declared later: each one maps to a configuration of its own.
  for (const auto& p : haptParams()) {
    std::set<std::string> seen;
    for (const auto& v : p.values) EXPECT_TRUE(seen.insert(fields(parsed(p.key, v))).second) << p.key << "=" << v;
  }
}

TEST(HaptParamsTest, DescriptionExplainsEveryValue) {
  // --help and the viewer show the description; a value it does not mention is a value the
  // user cannot learn about.
  for (const auto& p : haptParams())
    for (const auto& v : p.values)
      EXPECT_NE(p.description.find(v), std::string::npos) << p.key << ": '" << v << "' is not described";
}

TEST(HaptParamsTest, BackendAndSorterPassThrough) {
  RendererOptions o;
  o.backend = "osmesa";
  EXPECT_EQ(haptConfig(o).backend, "osmesa");
  EXPECT_EQ(haptConfig(o).sorter, HaptConfig{}.sorter);  // empty: the renderer's default
  o.sorter = "mpvonc";
  EXPECT_EQ(haptConfig(o).sorter, "mpvonc");
}

TEST(HaptParamsTest, UnknownKeyOrValueListsTheValidOnes) {
  try {
    (void)parsed("integrate", "simpson");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--integrate: unknown value 'simpson'; valid: ppi, table, preint, preint-whole, linear "
                           "(renderer 'hapt')");
  }
  try {
    (void)parsed("shading", "on");
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "--shading: renderer 'hapt' has no parameter 'shading'; valid: interp, "
                           "integrate, cull, projection");
  }
}
