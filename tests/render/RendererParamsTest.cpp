// The parameter declarations (render/RendererParams.h) and the registry's use of them: an
// unknown key or value is an Error naming the option and listing the valid ones, a
// malformed declaration is refused at registration, the default stands when a key is not
// given.
#include <gtest/gtest.h>

#include <string>

#include "core/Error.h"
#include "render/Renderer.h"
#include "render/RendererParams.h"

using namespace ptvr;

namespace {

const RendererParams kDeclared = {
    {"mode", {"fast", "exact"}, "exact", "fast or exact"},
    {"cull", {"on", "off"}, "on", "on culls, off does not"},
};

// The message of the Error `f` throws ("" when it throws none).
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

class NullRenderer : public Renderer {
public:
  explicit NullRenderer(RendererOptions o) : options(std::move(o)) {}
  std::string name() const override { return "null"; }
  ImageRGBA render(const Scene&, FrameStats&) override { return {}; }
  RendererOptions options;
};

}  // namespace

TEST(RendererParamsTest, FindsDeclaredKeysInOrder) {
  ASSERT_NE(findParam(kDeclared, "cull"), nullptr);
  EXPECT_EQ(findParam(kDeclared, "cull")->defaultValue, "on");
  EXPECT_EQ(findParam(kDeclared, "nope"), nullptr);
  EXPECT_EQ(paramKeys(kDeclared), (std::vector<std::string>{"mode", "cull"}));
}

TEST(RendererParamsTest, DeclaredKeysAndValuesPass) {
  EXPECT_EQ(errorOf([] { checkParams("r", kDeclared, {}); }), "");
  EXPECT_EQ(errorOf([] { checkParams("r", kDeclared, {{"mode", "fast"}, {"cull", "off"}}); }), "");
}

TEST(RendererParamsTest, UnknownValueNamesTheOptionAndListsTheValues) {
  EXPECT_EQ(errorOf([] { checkParams("r", kDeclared, {{"cull", "maybe"}}); }),
            "--cull: unknown value 'maybe'; valid: on, off (renderer 'r')");
}

TEST(RendererParamsTest, UnknownKeyNamesTheRendererAndListsTheKeys) {
  EXPECT_EQ(errorOf([] { checkParams("r", kDeclared, {{"colour", "red"}}); }),
            "--colour: renderer 'r' has no parameter 'colour'; valid: mode, cull");
  EXPECT_EQ(errorOf([] { checkParams("plain", {}, {{"cull", "on"}}); }),
            "--cull: renderer 'plain' has no parameter 'cull'; valid: none (it takes no parameters)");
}

TEST(RendererParamsTest, ValueInEffectIsTheGivenOneOrTheDefault) {
  EXPECT_EQ(paramValue("r", kDeclared, {}, "mode"), "exact");
  EXPECT_EQ(paramValue("r", kDeclared, {{"mode", "fast"}}, "mode"), "fast");
  EXPECT_NE(errorOf([] { (void)paramValue("r", kDeclared, {}, "nope"); }).find("valid: mode, cull"),
            std::string::npos);
}

TEST(RendererParamsTest, MalformedDeclarationsAreRefused) {
  const auto refused = [](RendererParams d, const std::string& what) {
    const std::string e = errorOf([&] { checkDeclaration("r", d); });
    EXPECT_NE(e.find(what), std::string::npos) << "got: '" << e << "'";
  };
  EXPECT_EQ(errorOf([] { checkDeclaration("r", kDeclared); }), "");
  refused({{"Mode", {"a"}, "a", "d"}}, "parameter 'Mode': not usable as an option name");
  refused({{"", {"a"}, "a", "d"}}, "not usable as an option name");
  refused({{"m", {"a"}, "a", "d"}, {"m", {"b"}, "b", "d"}}, "parameter 'm' is declared twice");
  refused({{"m", {}, "", "d"}}, "parameter 'm' has no values");
  refused({{"m", {"a", "a"}, "a", "d"}}, "value 'a' is declared twice");
  refused({{"m", {"a=b"}, "a=b", "d"}}, "value 'a=b' is empty or holds");
  refused({{"m", {"a/b"}, "a/b", "d"}}, "value 'a/b' is empty or holds");
  refused({{"m", {"a", "b"}, "c", "d"}}, "the default 'c' is not one of a, b");
  refused({{"m", {"a", "b"}, "", "d"}}, "the default '' is not one of a, b");
  refused({{"m", {"a"}, "a", ""}}, "parameter 'm' has no description");
}

TEST(RendererParamsTest, RegistryRefusesABadDeclaration) {
  RendererRegistry registry;
  const std::string e = errorOf([&] {
    registry.add("r", "d", [](const RendererOptions& o) { return std::make_unique<NullRenderer>(o); },
                 {}, {{"m", {"a"}, "b", "d"}});
  });
  EXPECT_NE(e.find("renderer 'r': parameter 'm': the default 'b'"), std::string::npos) << e;
  EXPECT_TRUE(registry.names().empty());
}

TEST(RendererParamsTest, RegistryChecksParamsBeforeTheFactoryRuns) {
  RendererRegistry registry;
  int made = 0;
  registry.add("r", "d",
               [&made](const RendererOptions& o) {
                 ++made;
                 return std::make_unique<NullRenderer>(o);
               },
               {}, kDeclared);
  registry.add("plain", "d", [&made](const RendererOptions& o) {
    ++made;
    return std::make_unique<NullRenderer>(o);
  });
  EXPECT_EQ(&registry.params("r"), &registry.entry("r").params);
  EXPECT_EQ(registry.params("r").size(), 2u);
  EXPECT_TRUE(registry.params("plain").empty());
  EXPECT_EQ(errorOf([&] { (void)registry.params("nope"); }),
            "--renderer: unknown renderer 'nope'; valid: plain, r");

  RendererOptions o;
  o.params = {{"mode", "fast"}};
  auto made1 = registry.create("r", o);
  EXPECT_EQ(made, 1);
  EXPECT_EQ(static_cast<NullRenderer&>(*made1).options.params.at("mode"), "fast");

  o.params = {{"mode", "slow"}};
  EXPECT_EQ(errorOf([&] { (void)registry.create("r", o); }),
            "--mode: unknown value 'slow'; valid: fast, exact (renderer 'r')");
  // A parameter of another renderer is not silently dropped.
  o.params = {{"mode", "fast"}};
  EXPECT_EQ(errorOf([&] { (void)registry.create("plain", o); }),
            "--mode: renderer 'plain' has no parameter 'mode'; valid: none (it takes no parameters)");
  EXPECT_EQ(made, 1);
}
