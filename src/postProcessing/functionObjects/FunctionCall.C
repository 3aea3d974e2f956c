#include "FunctionCall.H"

#include "argList/ArgList.H"
#include "error/error.H"

#include <algorithm>
#include <cctype>

namespace sphFoam
{
namespace
{
std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

//- "key=value" pieces of the text between the call's parentheses.
std::vector<std::string> splitArguments(const std::string& text, const std::string& call)
{
    std::vector<std::string> pieces;
    std::string piece;
    int depth = 0;
    for (char ch : text)
    {
        if (ch == '(') ++depth;
        if (ch == ')' && --depth < 0) break;
        if (ch == ',' && depth == 0) { pieces.push_back(piece); piece.clear(); continue; }
        piece += ch;
    }
    if (depth != 0) throw FatalError("postProcess -func '" + call + "': unbalanced parentheses");
    if (!trim(piece).empty() || !pieces.empty()) pieces.push_back(piece);
    return pieces;
}

//- The value text as dictionary syntax for the option's kind.
std::string dictionaryValue(const FunctionObjectOption& o, const std::string& value)
{
    using Kind = FunctionObjectOption::Kind;
    switch (o.kind)
    {
    case Kind::switchOption: return value.empty() ? "true" : value;
    case Kind::text:
    {
        std::string quoted = "\"";
        for (char ch : value) quoted += ch == '"' ? std::string("\\\"") : std::string(1, ch);
        return quoted + "\"";
    }
    case Kind::scalarPair: return value.front() == '(' ? value : "(" + value + ")";
    case Kind::scalar: break;
    }
    return value;
}

std::string optionNames(const FunctionObjectType& type)
{
    std::string names;
    for (const auto& o : type.options) names += (names.empty() ? "" : ", ") + o.keyword;
    return names;
}

const FunctionObjectOption* findOption(const FunctionObjectType& type, const std::string& keyword)
{
    for (const auto& o : type.options)
        if (o.keyword == keyword) return &o;
    return nullptr;
}

//- A postProcess option of another function than this one.
void refuseOthersOptions(const FunctionObjectType& type, const ArgList& args)
{
    for (const auto& other : functionObjectTypes())
        for (const auto& o : other.options)
            if (o.commandLine && &other != &type && !findOption(type, o.keyword) && args.found(o.keyword))
                throw FatalError("postProcess: -" + o.keyword + " is an option of " + other.name + ", not of "
                                 + type.name + " (its options: " + optionNames(type) + ")");
}
} // namespace

FunctionCall parseFunctionCall(const std::string& text)
{
    const std::string t = trim(text);
    FunctionCall call;
    const auto open = t.find('(');
    call.name = trim(t.substr(0, open));
    const bool nameOk = !call.name.empty() && std::all_of(call.name.begin(), call.name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_';
    });
    if (!nameOk || (open != std::string::npos && t.back() != ')'))
        throw FatalError("postProcess -func '" + text + "': expected NAME or 'NAME(key=value, ...)'");
    if (open == std::string::npos) return call;
    for (const std::string& piece : splitArguments(t.substr(open + 1, t.size() - open - 2), text))
    {
        const auto eq = piece.find('=');
        const std::string key = trim(piece.substr(0, eq));
        const std::string value = eq == std::string::npos ? "" : trim(piece.substr(eq + 1));
        if (key.empty() || (eq != std::string::npos && value.empty()))
            throw FatalError("postProcess -func '" + text + "': expected key=value, got '" + trim(piece) + "'");
        call.arguments.emplace_back(key, value);
    }
    return call;
}

Dictionary functionDictionary(const FunctionObjectType& type, const FunctionCall& call, const ArgList& args)
{
    refuseOthersOptions(type, args);
    std::string text = "type " + type.name + ";\n";
    std::vector<std::string> given;
    const auto add = [&](const FunctionObjectOption& o, const std::string& value, const std::string& from) {
        if (std::find(given.begin(), given.end(), o.keyword) != given.end())
            throw FatalError("postProcess -func " + type.name + ": '" + o.keyword + "' given twice (" + from + ")");
        if (value.empty() && o.kind != FunctionObjectOption::Kind::switchOption)
            throw FatalError("postProcess -func " + type.name + ": '" + o.keyword + "' needs a value <" + o.argName + ">");
        given.push_back(o.keyword);
        text += o.keyword + " " + dictionaryValue(o, value) + ";\n";
    };
    for (const auto& [key, value] : call.arguments)
    {
        const FunctionObjectOption* o = findOption(type, key);
        if (!o)
            throw FatalError("postProcess -func '" + call.name + "(" + key + "=...)': " + type.name + " has no option '"
                             + key + "'; its options: " + optionNames(type));
        add(*o, value, "in -func");
    }
    for (const auto& o : type.options)
        if (o.commandLine && args.found(o.keyword))
            add(o, o.kind == FunctionObjectOption::Kind::switchOption ? "" : args.option(o.keyword),
                "in -func and as -" + o.keyword);
    return Dictionary::parse(text, "postProcess -func " + type.name);
}
} // namespace sphFoam
