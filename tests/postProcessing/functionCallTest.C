// postProcess -func's calls: 'name(key=value, ...)' and the postProcess options
// become the function object's dictionary, the same keywords as controlDict's
// `functions`; what the function does not read is refused by name.
#include "FunctionCall.H"
#include "FunctionObjectTypes.H"

#include "argList/ArgList.H"
#include "error/error.H"

#include <gtest/gtest.h>

#include <string>
#include <vector>

using namespace sphFoam;

namespace
{
//- postProcess's options parsed from a command line (in a case that exists).
ArgList postProcessArgs(std::vector<std::string> words)
{
    ArgList args("postProcess", "test");
    args.addOption("func", "name", "");
    for (const auto& t : functionObjectTypes())
        for (const auto& o : t.options)
            if (o.commandLine && o.kind == FunctionObjectOption::Kind::switchOption) args.addBoolOption(o.keyword, "");
            else if (o.commandLine) args.addOption(o.keyword, o.argName, "");
    words.insert(words.begin(), {"postProcess", "-case", SPHFOAM_SOURCE_DIR});
    std::vector<char*> argv;
    for (auto& w : words) argv.push_back(w.data());
    args.parse(int(argv.size()), argv.data());
    return args;
}

Dictionary dictOf(const std::string& func, std::vector<std::string> options = {})
{
    const FunctionCall call = parseFunctionCall(func);
    options.insert(options.begin(), {"-func", func});
    return functionDictionary(*findFunctionObjectType(call.name), call, postProcessArgs(options));
}
} // namespace

TEST(FunctionCall, nameAndArguments)
{
    const FunctionCall plain = parseFunctionCall("openChannel");
    EXPECT_EQ(plain.name, "openChannel");
    EXPECT_TRUE(plain.arguments.empty());
    const FunctionCall c = parseFunctionCall(" damBreakFront(range=(0.8 3), columnWidth = 0.98) ");
    EXPECT_EQ(c.name, "damBreakFront");
    ASSERT_EQ(c.arguments.size(), 2u);
    EXPECT_EQ(c.arguments[0].first, "range");
    EXPECT_EQ(c.arguments[0].second, "(0.8 3)");
    EXPECT_EQ(c.arguments[1].second, "0.98");
    for (const char* bad : {"", "open Channel", "openChannel(", "openChannel(reach=(1 2)", "openChannel(=1)",
                            "openChannel(reach=)"})
        EXPECT_THROW(parseFunctionCall(bad), FatalError) << bad;
}

TEST(FunctionCall, argumentsAndOptionsBecomeTheDictionary)
{
    const Dictionary d = dictOf("openChannel(reach=3 10.8)", {"-average"});
    EXPECT_EQ(d.get<std::string>("type"), "openChannel");
    EXPECT_EQ(d.get<std::vector<double>>("reach"), (std::vector<double>{3, 10.8}));
    EXPECT_TRUE(d.get<bool>("average"));
    // The options postProcess has always had, spelt as before.
    const Dictionary f = dictOf("damBreakFront", {"-range", "0.35 3.2", "-reference", "/some dir/ko.csv"});
    EXPECT_EQ(f.get<std::vector<double>>("range"), (std::vector<double>{0.35, 3.2}));
    EXPECT_EQ(f.get<std::string>("reference"), "/some dir/ko.csv");
    EXPECT_EQ(dictOf("hydrostaticPressure", {"-margin", "0.15"}).get<double>("margin"), 0.15);
    // A keyword only the dictionary form has.
    EXPECT_EQ(dictOf("steadyState(window=10, measure=range)").get<std::string>("measure"), "range");
}

TEST(FunctionCall, refusesWhatTheFunctionDoesNotRead)
{
    const auto message = [](const std::string& func, std::vector<std::string> options) {
        try
        {
            dictOf(func, options);
        }
        catch (const FatalError& e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string other = message("openChannel", {"-margin", "0.1"});
    EXPECT_NE(other.find("-margin is an option of hydrostaticPressure, not of openChannel"), std::string::npos) << other;
    const std::string unknown = message("openChannel(margn=1)", {});
    EXPECT_NE(unknown.find("no option 'margn'"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("average, reach"), std::string::npos) << unknown;
    const std::string twice = message("openChannel(average=true)", {"-average"});
    EXPECT_NE(twice.find("given twice"), std::string::npos) << twice;
}

TEST(FunctionObjectTypes, everyTypeByName)
{
    EXPECT_EQ(functionObjectTypeNames(), "steadyState, openChannel, damBreakFront, hydrostaticPressure, wallShear");
    EXPECT_EQ(FunctionObject::types().size(), functionObjectTypes().size());
    for (const auto& t : functionObjectTypes())
    {
        EXPECT_EQ(findFunctionObjectType(t.name), &t);
        EXPECT_TRUE(bool(t.make)) << t.name;
        EXPECT_FALSE(t.description.empty()) << t.name;
    }
    EXPECT_EQ(findFunctionObjectType("probes"), nullptr);
    EXPECT_TRUE(findFunctionObjectType("hydrostaticPressure")->latestTimeByDefault);
}
