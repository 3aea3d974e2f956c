#include "Tokenizer.H"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace sphFoam
{
bool isWordChar(char c)
{
    const unsigned char u = static_cast<unsigned char>(c);
    if (std::isspace(u) || u == 0) return false;
    switch (c)
    {
        case '"': case ';': case '{': case '}': case '[': case ']': return false;
        default: return true;
    }
}

bool parseNumber(const std::string& text, double& value, bool& integer)
{
    if (text.empty()) return false;
    for (char c : text)
    {
        if (!(std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-'))
            return false;
    }
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v)) return false;
    value = v;
    integer = text.find_first_of(".eE") == std::string::npos;
    return true;
}

namespace
{
class Lexer
{
public:
    Lexer(const std::string& text, const std::string& file) : s_(text), file_(file) {}

    TokenList run()
    {
        while (!out_.failed)
        {
            skipSpaceAndComments();
            if (out_.failed || i_ >= s_.size()) break;
            const char c = s_[i_];
            if (c == '"') readString();
            else if (c == '(' || c == ')' || c == '[' || c == ']' || c == '{' || c == '}' || c == ';')
            {
                push(Token::Kind::punctuation, std::string(1, c), line_);
                ++i_;
            }
            else if (c == '$' && i_ + 1 < s_.size() && s_[i_ + 1] == '{') readBracedVariable();
            else if (startsNumber()) readNumberOrWord();
            else readWord();
        }
        return std::move(out_);
    }

private:
    const std::string& s_;
    const std::string& file_;
    size_t i_ = 0;
    int line_ = 1;
    TokenList out_;

    char at(size_t k) const { return k < s_.size() ? s_[k] : '\0'; }

    void fail(int line, const std::string& what)
    {
        out_.failed = true;
        out_.errorLine = line;
        out_.errorWhat = what;
    }

    void push(Token::Kind kind, std::string text, int line)
    {
        Token t;
        t.kind = kind;
        t.text = std::move(text);
        t.file = file_;
        t.line = line;
        out_.tokens.push_back(std::move(t));
    }

    void skipSpaceAndComments()
    {
        while (i_ < s_.size())
        {
            const char c = s_[i_];
            if (c == '\n') { ++line_; ++i_; }
            else if (std::isspace(static_cast<unsigned char>(c)) || c == '\0') ++i_;
            else if (c == '/' && at(i_ + 1) == '/')
            {
                while (i_ < s_.size() && s_[i_] != '\n') ++i_;
            }
            else if (c == '/' && at(i_ + 1) == '*')
            {
                const int start = line_;
                i_ += 2;
                bool closed = false;
                while (i_ < s_.size())
                {
                    if (s_[i_] == '*' && at(i_ + 1) == '/') { i_ += 2; closed = true; break; }
                    if (s_[i_] == '\n') ++line_;
                    ++i_;
                }
                if (!closed) { fail(start, "has an unclosed comment '/*' (no '*/' before the end of the file)"); return; }
            }
            else return;
        }
    }

    // OpenFOAM string rules: \" is a quote, backslash-newline continues the
    // line, other backslashes are kept; an unescaped newline is an error.
    void readString()
    {
        const int start = line_;
        ++i_;
        std::string buf;
        bool escaped = false;
        while (i_ < s_.size())
        {
            const char c = s_[i_++];
            if (c == '"')
            {
                if (!escaped) { push(Token::Kind::string, std::move(buf), start); return; }
                buf.pop_back();
                escaped = false;
            }
            else if (c == '\n')
            {
                ++line_;
                if (!escaped) break;
                buf.pop_back();
                escaped = false;
            }
            else if (c == '\\') escaped = !escaped;
            else escaped = false;
            buf += c;
        }
        fail(start, "has an unclosed string: missing '\"' before the end of the line");
    }

    void readBracedVariable()
    {
        const int start = line_;
        const size_t begin = i_;
        i_ += 2;
        int depth = 1;
        while (i_ < s_.size())
        {
            const char c = s_[i_++];
            if (c == '\n') { ++line_; break; }
            if (c == '{') ++depth;
            else if (c == '}' && --depth == 0)
            {
                push(Token::Kind::word, s_.substr(begin, i_ - begin), start);
                return;
            }
        }
        fail(start, "has an unclosed variable '${': missing '}'");
    }

    bool startsNumber() const
    {
        const char c = s_[i_];
        auto digit = [](char d) { return std::isdigit(static_cast<unsigned char>(d)) != 0; };
        if (digit(c)) return true;
        if (c == '.') return digit(at(i_ + 1));
        if (c == '-' || c == '+') return digit(at(i_ + 1)) || (at(i_ + 1) == '.' && digit(at(i_ + 2)));
        return false;
    }

    void readNumberOrWord()
    {
        size_t j = i_;
        while (j < s_.size())
        {
            const char c = s_[j];
            if (std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-') ++j;
            else break;
        }
        const std::string run = s_.substr(i_, j - i_);
        const char next = at(j);
        double v = 0;
        bool integer = false;
        const bool ends = next == '\0' || next == '(' || next == ')' || !isWordChar(next)
                          || (next == '/' && (at(j + 1) == '/' || at(j + 1) == '*'));
        if (ends && parseNumber(run, v, integer))
        {
            push(Token::Kind::number, run, line_);
            out_.tokens.back().number = v;
            out_.tokens.back().integer = integer;
            i_ = j;
            return;
        }
        readWord();
    }

    // Word: word characters, with '(' ')' allowed while they balance inside it.
    void readWord()
    {
        const size_t begin = i_;
        int depth = 0;
        while (i_ < s_.size())
        {
            const char c = s_[i_];
            if (!isWordChar(c)) break;
            if (c == '/' && (at(i_ + 1) == '/' || at(i_ + 1) == '*') && i_ > begin) break;
            if (c == '(')
            {
                if (i_ == begin) break;
                ++depth;
            }
            else if (c == ')')
            {
                if (depth == 0) break;
                --depth;
            }
            ++i_;
        }
        if (i_ == begin) ++i_;   // never stall: take the odd character as a word
        push(Token::Kind::word, s_.substr(begin, i_ - begin), line_);
    }
};
} // namespace

TokenList tokenize(const std::string& text, const std::string& file)
{
    return Lexer(text, file).run();
}

std::string tokenText(const Token& t)
{
    if (t.kind != Token::Kind::string) return t.text;
    std::string s = "\"";
    for (char c : t.text)
    {
        if (c == '"') s += "\\\"";
        else if (c == '\n') s += "\\\n";
        else s += c;
    }
    s += '"';
    return s;
}

std::string joinTokens(const std::vector<Token>& tokens)
{
    std::string s;
    for (size_t k = 0; k < tokens.size(); ++k)
    {
        const Token& t = tokens[k];
        if (k > 0)
        {
            const Token& p = tokens[k - 1];
            const bool afterOpen = p.isPunct('(') || p.isPunct('[') || p.isPunct('{');
            const bool beforeClose = t.isPunct(')') || t.isPunct(']') || t.isPunct('}');
            const bool counted = p.kind == Token::Kind::number && p.integer && (t.isPunct('(') || t.isPunct('{'));
            if (!afterOpen && !beforeClose && !counted) s += ' ';
        }
        s += tokenText(t);
    }
    return s;
}
} // namespace sphFoam
