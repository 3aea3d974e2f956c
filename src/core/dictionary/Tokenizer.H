// Lexer for OpenFOAM-syntax dictionaries.
//
// Produces Tokens (word, string, number, punctuation) with file and line.
// Special words: "#name" (directive) and "$name" / "${...}" (variable), kept as
// Kind::word with their leading '#' / '$' for the parser to act on.
// OpenFOAM's word rules: a word may contain ( ) when they balance inside it, so
// `div(phi,U)` is one word; a number directly followed by '(' or '{' is a
// number (counted list `3(1 2 3)`, uniform list `3{0.5}`).
//
// A lexical error (unclosed string or comment) does not throw here: the token
// list ends where the error is and `error` says what and where, so the parser
// can report it together with the keyword being read.
#pragma once

#include "Dictionary.H"

#include <string>
#include <vector>

namespace sphFoam
{
struct TokenList
{
    std::vector<Token> tokens;
    bool failed = false;
    int errorLine = 0;
    std::string errorWhat;
};

//- Split text into tokens; comments are dropped.
TokenList tokenize(const std::string& text, const std::string& file);

//- True when c may appear inside a word (parentheses handled by the caller).
bool isWordChar(char c);

//- Parse text as a whole number (int or float); false when it is not one.
bool parseNumber(const std::string& text, double& value, bool& integer);

//- Token as it is written in dictionary syntax (strings quoted and escaped).
std::string tokenText(const Token& t);

//- Tokens joined as dictionary syntax: "(1 2 3)", "3{0.5}", "Gauss linear".
std::string joinTokens(const std::vector<Token>& tokens);
} // namespace sphFoam
