#include "Dictionary.H"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <optional>
#include <string_view>
#include <system_error>

namespace fs = std::filesystem;

namespace seep {

namespace {

std::size_t editDistance(const std::string& a, const std::string& b);

std::string located(const std::string& file, int line, const std::string& message)
{
    if (file.empty()) return message;
    if (line <= 0) return file + ": " + message;
    return file + ":" + std::to_string(line) + ": " + message;
}

} // namespace

InputError::InputError(const std::string& file, int line, const std::string& message)
    : std::runtime_error(located(file, line, message)), file_(file), line_(line), message_(message)
{}

namespace {

// ---------------------------------------------------------------------------------------------
// Characters, numbers and how tokens are shown in messages

bool isWordChar(char c)
{
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("_.:<>-+").find(c) != std::string_view::npos;
}

bool skipDigits(std::string_view s, std::size_t& i)
{
    const std::size_t start = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i > start;
}

void skipSign(std::string_view s, std::size_t& i)
{
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
}

// [+-] (digits [. [digits]] | . digits) [(e|E) [+-] digits]
bool isNumber(std::string_view s)
{
    std::size_t i = 0;
    skipSign(s, i);
    const bool integerPart = skipDigits(s, i);
    bool fractionPart = false;
    if (i < s.size() && s[i] == '.') fractionPart = skipDigits(s, ++i);
    if (!integerPart && !fractionPart) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E'))
    {
        skipSign(s, ++i);
        if (!skipDigits(s, i)) return false;
    }
    return i == s.size();
}

bool isInteger(std::string_view s)
{
    std::size_t i = 0;
    skipSign(s, i);
    return skipDigits(s, i) && i == s.size();
}

// std::from_chars, which is locale-independent but refuses a leading '+'.
template<class N>
std::optional<N> toNumber(const std::string& text, bool& outOfRange)
{
    const char* first = text.data();
    const char* last = first + text.size();
    if (first != last && *first == '+') ++first;
    N value{};
    const auto [end, error] = std::from_chars(first, last, value);
    outOfRange = error == std::errc::result_out_of_range;
    if (error != std::errc() || end != last) return std::nullopt;
    return value;
}

bool isPunct(const Token* token, char c)
{
    return token && token->type == Token::Type::punctuation && token->text[0] == c;
}

bool isMacro(const Token& token) { return token.type == Token::Type::word && token.text[0] == '$'; }

bool isDirective(const Token& token) { return token.type == Token::Type::word && token.text[0] == '#'; }

bool isName(const Token* token)
{
    return token && (token->type == Token::Type::word || token->type == Token::Type::string);
}

Token punctuation(char c, const SourcePosition& where)
{
    return Token{Token::Type::punctuation, std::string(1, c), where, {}};
}

std::string shown(const Token& token)
{
    return token.type == Token::Type::string ? '"' + token.text + '"' : token.text;
}

std::string shown(const std::vector<Token>& tokens, std::size_t begin = 0, std::size_t end = std::string::npos)
{
    end = std::min(end, tokens.size());
    std::string text;
    for (std::size_t i = begin; i < end; ++i)
    {
        if (i > begin) // `(1 2)`, `1 [m/s]`
        {
            const bool afterOpening = isPunct(&tokens[i - 1], '(') || isPunct(&tokens[i - 1], '[');
            const bool beforeClosing = isPunct(&tokens[i], ')') || isPunct(&tokens[i], ']');
            if (!afterOpening && !beforeClosing) text += ' ';
        }
        text += shown(tokens[i]);
    }
    constexpr std::size_t maxLength = 60;
    if (text.size() > maxLength) text = text.substr(0, maxLength - 3) + "...";
    return text;
}

// " (from $xInlet, line 21; $H1, line 17)" for a value with parts copied from macros (each named
// as used in the value): where the copied text was written, with its file when that is not
// `file` (an #include)
std::string macroOrigin(const std::vector<Token>& tokens, const std::string& file)
{
    std::string origin;
    std::set<std::string> named;
    for (const Token& t : tokens)
        if (!t.macro.empty() && named.insert(t.macro).second)
            origin += (origin.empty() ? " (from " : "; ") + t.macro + ", " +
                      (t.where.file == file ? "line " : t.where.file + ":") + std::to_string(t.where.line);
    return origin.empty() ? "" : origin + ")";
}

// "found '...'" for the value of an entry
std::string foundValue(const Entry& entry)
{
    if (entry.isDict()) return "found a dictionary";
    if (entry.tokens.empty()) return "found nothing";
    return "found '" + shown(entry.tokens) + "'" + macroOrigin(entry.tokens, entry.where.file);
}

std::string joined(const std::set<std::string>& words)
{
    if (words.empty()) return "(none)";
    std::string text;
    for (const std::string& word : words) text += (text.empty() ? "" : ", ") + word;
    return text;
}

// ---------------------------------------------------------------------------------------------
// Reading files

std::string readText(const fs::path& path, const std::string& errorFile, int errorLine, const std::string& subject)
{
    std::error_code ec;
    if (!fs::exists(path, ec)) throw InputError(errorFile, errorLine, subject + ": it does not exist");
    if (fs::is_directory(path, ec)) throw InputError(errorFile, errorLine, subject + ": it is a directory");
    // A device or a pipe (/dev/zero, a FIFO) would be read without end, and so may the kernel's
    // files that call themselves regular (/proc/kmsg).
    const std::string canonical = fs::weakly_canonical(path, ec).string();
    const bool kernel = canonical.rfind("/proc/", 0) == 0 || canonical.rfind("/sys/", 0) == 0;
    if (!fs::is_regular_file(path, ec) || kernel)
        throw InputError(errorFile, errorLine, subject + ": it is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(errorFile, errorLine, subject + ": it cannot be opened (permissions?)");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) throw InputError(errorFile, errorLine, subject + ": read error");
    return text;
}

fs::path canonicalPath(const fs::path& path)
{
    std::error_code ec;
    fs::path canonical = fs::weakly_canonical(path, ec);
    return ec ? path.lexically_normal() : canonical;
}

// ---------------------------------------------------------------------------------------------
// Tokenizer

class Lexer
{
public:
    Lexer(const std::string& text, const std::string& file, int firstLine) : text_(text), file_(file), line_(firstLine)
    {}

    std::vector<Token> tokens()
    {
        std::vector<Token> tokens;
        while (skipBlanksAndComments()) tokens.push_back(next());
        return tokens;
    }

private:
    const std::string& text_;
    std::string file_;
    std::size_t pos_ = 0;
    int line_;

    bool atEnd() const { return pos_ >= text_.size(); }
    char at(std::size_t ahead = 0) const { return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0'; }

    void advance()
    {
        if (text_[pos_] == '\n') ++line_;
        ++pos_;
    }

    // Returns false at the end of the text.
    bool skipBlanksAndComments()
    {
        while (!atEnd())
        {
            if (std::isspace(static_cast<unsigned char>(at())))
            {
                advance();
            }
            else if (at() == '/' && at(1) == '/')
            {
                while (!atEnd() && at() != '\n') advance();
            }
            else if (at() == '/' && at(1) == '*')
            {
                skipBlockComment();
            }
            else
            {
                return true;
            }
        }
        return false;
    }

    void skipBlockComment()
    {
        const int startLine = line_;
        advance();
        advance();
        while (!atEnd())
        {
            if (at() == '*' && at(1) == '/')
            {
                advance();
                advance();
                return;
            }
            advance();
        }
        throw InputError(file_, startLine, "unterminated comment: '/*' without '*/'");
    }

    Token next()
    {
        const char c = at();
        if (std::string_view("(){};[]").find(c) != std::string_view::npos)
        {
            Token token = punctuation(c, {file_, line_});
            advance();
            return token;
        }
        if (c == '"') return readString();
        if (isWordChar(c) || c == '$' || c == '#') return readWord();
        throw InputError(file_, line_, std::string("unexpected character '") + c + "'");
    }

    Token readString()
    {
        const int startLine = line_;
        advance();
        std::string text;
        while (!atEnd())
        {
            if (at() == '"')
            {
                advance();
                return Token{Token::Type::string, text, {file_, startLine}, {}};
            }
            if (at() == '\\' && (at(1) == '"' || at(1) == '\\')) advance();
            text += at();
            advance();
        }
        throw InputError(file_, startLine, "unterminated string: '\"' without closing '\"'");
    }

    // Also `$macro` and `#directive`: the first character may be '$' or '#'. A '/' after the first
    // character belongs to the word unless it starts a comment, for units: `m/s`, `kg/m3`.
    Token readWord()
    {
        const std::size_t start = pos_;
        const int line = line_;
        advance();
        while (!atEnd() && (isWordChar(at()) || (at() == '/' && at(1) != '/' && at(1) != '*'))) advance();
        std::string text = text_.substr(start, pos_ - start);
        const Token::Type type = isNumber(text) ? Token::Type::number : Token::Type::word;
        return Token{type, std::move(text), {file_, line}, {}};
    }
};

} // namespace

// ---------------------------------------------------------------------------------------------
// Recursive-descent parser. Macros and #include are resolved while parsing, so a parsed
// Dictionary holds only plain entries. A list entry keeps its tokens; a dictionary inside a list
// is parsed like any other (macros, includes) and stored back as the tokens `{ key value; ... }`,
// which getDictList parses again.

class DictionaryParser
{
public:
    struct Context
    {
        std::vector<const Dictionary*> scopes;                  // open dictionaries for $macro lookup, outermost first
        std::vector<std::pair<fs::path, std::string>> includes; // files being read: canonical, as named
        std::size_t copiedTokens = 0;                           // by macros so far, against maxCopiedTokens
    };

    // Limits that keep a faulty file (found by tests/fuzz/dictionaryFuzzer.C) an error instead of a
    // stack overflow or a runaway expansion: `a0 (1 2); a1 ($a0 $a0); a2 ($a1 $a1); ...` doubles at
    // each line. Real cases nest a few levels and copy a few hundred tokens.
    static constexpr std::size_t maxNesting = 64;
    static constexpr std::size_t maxCopiedTokens = 200000; // about 30 MB of tokens, a second to copy

    DictionaryParser(std::vector<Token> tokens, std::string file, Context& context)
        : tokens_(std::move(tokens)), file_(std::move(file)), context_(context)
    {}

    // `enclosing`, if any, is searched for macros after the text itself.
    static Dictionary parseText(const std::string& text, const std::string& fileName, int firstLine,
                                const Dictionary* enclosing)
    {
        Dictionary dict;
        dict.name_ = fileName;
        dict.where_ = {fileName, 0};
        Context context;
        if (enclosing) context.scopes.push_back(enclosing);
        context.includes.emplace_back(canonicalPath(fileName), fileName);
        DictionaryParser parser(Lexer(text, fileName, firstLine).tokens(), fileName, context);
        parser.parseBody(dict, End::file);
        return dict;
    }

    static std::vector<std::pair<std::string, Dictionary>> parseDictList(const Dictionary& owner, const Entry& entry);

    // A deep copy named `name`, its sub-dictionaries renamed to match.
    static Dictionary renamed(const Dictionary& dict, const std::string& name)
    {
        Dictionary copy;
        copy.name_ = name;
        copy.where_ = dict.where_;
        for (Entry entry : dict.entries_)
        {
            if (entry.isDict())
                entry.dict = std::make_shared<Dictionary>(renamed(*entry.dict, name + "/" + entry.keyword));
            copy.entries_.push_back(std::move(entry));
        }
        return copy;
    }

private:
    enum class End { file, brace };

    std::vector<Token> tokens_;
    std::size_t pos_ = 0;
    std::string file_;
    Context& context_;

    const Token* peek(std::size_t ahead = 0) const
    {
        return pos_ + ahead < tokens_.size() ? &tokens_[pos_ + ahead] : nullptr;
    }
    const Token& take() { return tokens_[pos_++]; }

    static InputError error(const Token& at, const std::string& message)
    {
        return InputError(at.where.file, at.where.line, message);
    }

    void parseBody(Dictionary& dict, End end)
    {
        if (context_.scopes.size() > maxNesting)
        { // the file's top level and maxNesting below it
            throw InputError(dict.where_.file, dict.where_.line,
                             "a dictionary nested deeper than " + std::to_string(maxNesting) +
                                 " levels opens here (a missing '}'?)");
        }
        context_.scopes.push_back(&dict);
        parseEntries(dict, end);
        context_.scopes.pop_back();
    }

    void parseEntries(Dictionary& into, End end);
    void parseEntry(Dictionary& into, bool atFileTop);
    std::vector<Token> parseValue(const Token& keyword, const std::string& dictName);
    std::shared_ptr<const Dictionary> dictionaryAlias();
    void directive(const Token& token, Dictionary& into);
    void include(const Token& directive, const std::string& name, Dictionary& into);
    void merge(const Token& macro, Dictionary& into);
    const Entry& resolve(const Token& macro) const;
    static const Entry* findScoped(const Dictionary& dict, const std::string& path);
    static void appendTokens(const Dictionary& dict, std::vector<Token>& out);
    static std::size_t tokenCount(const Dictionary& dict);
    void chargeCopy(const Token& macro, std::size_t tokens);
};

void DictionaryParser::parseEntries(Dictionary& into, End end)
{
    for (;;)
    {
        const Token* token = peek();
        if (!token)
        {
            if (end == End::brace)
            {
                throw InputError(into.where_.file, into.where_.line,
                                 "unclosed '{' of dictionary '" + into.name_ + "' (missing '}')");
            }
            return;
        }
        if (isPunct(token, '}'))
        {
            if (end == End::file) throw error(*token, "unexpected '}' (no matching '{')");
            take();
            return;
        }
        if (isPunct(token, ';'))
        { // tolerated, as after `}`
            take();
            continue;
        }
        parseEntry(into, end == End::file);
    }
}

void DictionaryParser::parseEntry(Dictionary& into, bool atFileTop)
{
    const Token& first = take();
    if (isDirective(first)) return directive(first, into);
    if (isMacro(first)) return merge(first, into);
    if (!isName(&first)) throw error(first, "expected a keyword, found '" + shown(first) + "'");

    Entry entry;
    entry.keyword = first.text;
    entry.where = first.where;
    const std::string dictName = into.name_ + "/" + entry.keyword;
    if (isPunct(peek(), '{'))
    {
        entry.dict = std::make_shared<Dictionary>();
        entry.dict->name_ = dictName;
        entry.dict->where_ = take().where;
        parseBody(*entry.dict, End::brace);
        if (atFileTop && entry.keyword == "FoamFile") return; // the header is only checked for syntax
    }
    else if (std::shared_ptr<const Dictionary> aliased = dictionaryAlias())
    {
        entry.dict = std::make_shared<Dictionary>(renamed(*aliased, dictName));
    }
    else
    {
        entry.tokens = parseValue(first, into.name_);
    }
    into.add(std::move(entry));
}

// The value up to `;`, with macros expanded and dictionaries inside lists parsed.
std::vector<Token> DictionaryParser::parseValue(const Token& keyword, const std::string& dictName)
{
    const std::string what = "keyword '" + keyword.text + "': ";
    const auto missingSemicolon = [&](const std::string& where) {
        return error(keyword, what + "missing ';' " + where);
    };
    std::vector<Token> value;
    std::vector<SourcePosition> open; // unclosed '('
    const auto unclosed = [&] {
        return InputError(open.back().file, open.back().line, what + "unclosed '(' (missing ')')");
    };

    for (;;)
    {
        const Token* token = peek();
        if (!token)
        {
            if (!open.empty()) throw unclosed();
            throw missingSemicolon("at end of file");
        }
        if (isPunct(token, ';') || isPunct(token, '}'))
        {
            if (!open.empty()) throw unclosed();
            if (isPunct(token, '}')) throw missingSemicolon("after its value, before '}'");
            take();
            return value;
        }
        if (isPunct(token, '{'))
        {
            if (open.empty()) throw missingSemicolon("after its value, before '{'");
            Dictionary element;
            element.name_ = dictName + "/" + keyword.text;
            element.where_ = take().where;
            parseBody(element, End::brace);
            appendTokens(element, value);
            continue;
        }
        take();
        if (isPunct(token, '('))
        {
            open.push_back(token->where);
        }
        else if (isPunct(token, ')'))
        {
            if (open.empty()) throw error(*token, what + "unexpected ')' (no matching '(')");
            open.pop_back();
        }
        else if (isMacro(*token))
        {
            const Entry& macro = resolve(*token);
            chargeCopy(*token, macro.isDict() ? tokenCount(*macro.dict) : macro.tokens.size());
            const std::size_t first = value.size();
            if (macro.isDict())
                appendTokens(*macro.dict, value);
            else
                value.insert(value.end(), macro.tokens.begin(), macro.tokens.end());
            for (std::size_t k = first; k < value.size(); ++k) value[k].macro = token->text;
            continue;
        }
        else if (isDirective(*token))
        {
            if (token->text == "#include") throw error(*token, "#include is only allowed where an entry may start");
            throw error(*token, "unknown directive '" + token->text + "'");
        }
        value.push_back(*token);
    }
}

// `key $dict;` makes `key` a copy of the dictionary named by the macro.
std::shared_ptr<const Dictionary> DictionaryParser::dictionaryAlias()
{
    const Token* macro = peek();
    if (!macro || !isMacro(*macro) || !isPunct(peek(1), ';')) return nullptr;
    const Entry& target = resolve(*macro);
    if (!target.isDict()) return nullptr;
    chargeCopy(*macro, tokenCount(*target.dict));
    take();
    take();
    return target.dict;
}

void DictionaryParser::directive(const Token& token, Dictionary& into)
{
    if (token.text != "#include")
    {
        throw error(token, "unknown directive '" + token.text + "' (only #include is supported)");
    }
    const Token* name = peek();
    if (!name || name->type != Token::Type::string)
    {
        throw error(token, "#include must be followed by a quoted file name");
    }
    include(token, take().text, into);
}

void DictionaryParser::include(const Token& directive, const std::string& name, Dictionary& into)
{
    const fs::path path = (fs::path(file_).parent_path() / name).lexically_normal();
    const std::string pathName = path.string();
    const fs::path canonical = canonicalPath(path);
    const auto isOpen = [&](const auto& open) { return open.first == canonical; };
    if (std::any_of(context_.includes.begin(), context_.includes.end(), isOpen))
    {
        std::string chain;
        for (const auto& open : context_.includes) chain += open.second + " -> ";
        throw error(directive, "#include cycle: " + chain + pathName);
    }
    const std::string text =
        readText(path, directive.where.file, directive.where.line, "cannot read included file '" + pathName + "'");
    context_.includes.emplace_back(canonical, pathName);
    DictionaryParser(Lexer(text, pathName, 1).tokens(), pathName, context_).parseEntries(into, End::file);
    context_.includes.pop_back();
}

// `$base;` standing as an entry: copies the entries of dictionary `base`.
void DictionaryParser::merge(const Token& macro, Dictionary& into)
{
    // Held by pointer: adding to `into` may move the entry that owns it.
    const std::shared_ptr<const Dictionary> source = resolve(macro).dict;
    if (!source)
    {
        throw error(macro, "macro '" + macro.text + "' standing as an entry must name a dictionary");
    }
    chargeCopy(macro, tokenCount(*source));
    for (Entry entry : source->entries_)
    {
        if (entry.isDict())
            entry.dict = std::make_shared<Dictionary>(renamed(*entry.dict, into.name_ + "/" + entry.keyword));
        into.add(std::move(entry));
    }
}

// `$a.b` is searched from the innermost open dictionary outwards, `$:a.b` from the top level.
const Entry& DictionaryParser::resolve(const Token& macro) const
{
    std::string path = macro.text.substr(1);
    const bool fromTop = !path.empty() && path[0] == ':';
    if (fromTop) path.erase(0, 1);
    if (path.empty()) throw error(macro, "'" + macro.text + "' must be followed by a keyword");

    const Entry* found = nullptr;
    const auto& scopes = context_.scopes;
    if (fromTop)
    {
        if (!scopes.empty()) found = findScoped(*scopes.front(), path);
    }
    else
    {
        for (auto scope = scopes.rbegin(); scope != scopes.rend() && !found; ++scope) found = findScoped(**scope, path);
    }
    if (!found)
    {
        std::set<std::string> defined;
        for (const Dictionary* scope : scopes)
            for (const Entry& e : scope->entries_) defined.insert(e.keyword);
        // every keyword as near as the nearest: `$H2` with H1 and H22 defined names both
        const std::string near = nearestWord(path, defined);
        std::string suggestion;
        if (!near.empty())
            for (const std::string& d : defined)
                if (editDistance(d, path) == editDistance(near, path))
                    suggestion += (suggestion.empty() ? "; did you mean '$" : "' or '$") + d;
        throw error(macro, "undefined macro '" + macro.text + "'" + (suggestion.empty() ? "" : suggestion + "'?"));
    }
    found->usedAsMacro = true;
    return *found;
}

// A keyword may itself contain dots, so every split of `a.b.c` is tried.
const Entry* DictionaryParser::findScoped(const Dictionary& dict, const std::string& path)
{
    if (const Entry* entry = dict.lookup(path)) return entry;
    for (std::size_t dot = path.find('.'); dot != std::string::npos; dot = path.find('.', dot + 1))
    {
        const Entry* head = dict.lookup(path.substr(0, dot));
        if (!head || !head->isDict()) continue;
        if (const Entry* entry = findScoped(*head->dict, path.substr(dot + 1))) return entry;
    }
    return nullptr;
}

void DictionaryParser::appendTokens(const Dictionary& dict, std::vector<Token>& out)
{
    out.push_back(punctuation('{', dict.where_));
    for (const Entry& entry : dict.entries_)
    {
        out.push_back(Token{Token::Type::word, entry.keyword, entry.where, {}});
        if (entry.isDict())
        {
            appendTokens(*entry.dict, out);
        }
        else
        {
            out.insert(out.end(), entry.tokens.begin(), entry.tokens.end());
            out.push_back(punctuation(';', entry.where));
        }
    }
    out.push_back(punctuation('}', dict.where_));
}

std::size_t DictionaryParser::tokenCount(const Dictionary& dict)
{
    std::size_t count = 2;
    for (const Entry& entry : dict.entries_)
        count += 1 + (entry.isDict() ? tokenCount(*entry.dict) : entry.tokens.size() + 1);
    return count;
}

void DictionaryParser::chargeCopy(const Token& macro, std::size_t tokens)
{
    context_.copiedTokens += tokens;
    if (context_.copiedTokens > maxCopiedTokens)
    {
        throw error(macro, "macro '" + macro.text + "': macros in this file expand to more than " +
                               std::to_string(maxCopiedTokens) +
                               " tokens (a macro that copies itself, doubled "
                               "at each level?)");
    }
}

std::vector<std::pair<std::string, Dictionary>> DictionaryParser::parseDictList(const Dictionary& owner,
                                                                                const Entry& entry)
{
    const std::string expected = "keyword '" + entry.keyword +
                                 "': expected a list of dictionaries "
                                 "( name { ... } ... ), ";
    if (entry.isDict() || !isPunct(entry.tokens.empty() ? nullptr : &entry.tokens.front(), '('))
    {
        throw InputError(entry.where.file, entry.where.line, expected + foundValue(entry));
    }
    Context context;
    DictionaryParser parser(entry.tokens, entry.where.file, context);
    parser.take();
    std::vector<std::pair<std::string, Dictionary>> list;
    while (!isPunct(parser.peek(), ')'))
    {
        std::string name;
        if (isName(parser.peek()) && isPunct(parser.peek(1), '{')) name = parser.take().text;
        const Token* brace = parser.peek();
        if (!isPunct(brace, '{'))
        {
            const Token& at = brace ? *brace : entry.tokens.back();
            throw error(at, expected + "found '" + shown(at) + "' in the list");
        }
        Dictionary element;
        element.name_ = owner.name_ + "/" + entry.keyword + "/" + (name.empty() ? std::to_string(list.size()) : name);
        element.where_ = parser.take().where;
        parser.parseBody(element, End::brace);
        list.emplace_back(name, std::move(element));
    }
    parser.take();
    if (const Token* extra = parser.peek()) throw error(*extra, expected + "found '" + shown(*extra) + "' after it");
    return list;
}

// ---------------------------------------------------------------------------------------------
// Dictionary

Dictionary Dictionary::readFile(const fs::path& file)
{
    const std::string fileName = file.string();
    return DictionaryParser::parseText(readText(file, fileName, 0, "cannot read file"), fileName, 1, nullptr);
}

Dictionary Dictionary::parse(const std::string& text, const std::string& fileName)
{
    return DictionaryParser::parseText(text, fileName, 1, nullptr);
}

const Entry* Dictionary::lookup(const std::string& keyword) const
{
    for (const Entry& entry : entries_)
    {
        if (entry.keyword == keyword) return &entry;
    }
    return nullptr;
}

void Dictionary::add(Entry entry)
{
    for (Entry& existing : entries_)
    {
        if (existing.keyword == entry.keyword)
        {
            existing = std::move(entry);
            return;
        }
    }
    entries_.push_back(std::move(entry));
}

bool Dictionary::found(const std::string& keyword) const { return lookup(keyword) != nullptr; }

bool Dictionary::isDict(const std::string& keyword) const
{
    const Entry* entry = lookup(keyword);
    return entry && entry->isDict();
}

const Entry& Dictionary::entry(const std::string& keyword) const
{
    if (const Entry* entry = lookup(keyword)) return *entry;
    std::string hint;
    std::size_t best = std::max<std::size_t>(1, keyword.size() / 3) + 1; // a third of its letters wrong, or one
    for (const Entry& e : entries_)                                      // the nearest misspelling of it
        if (const std::size_t distance = editDistance(e.keyword, keyword); distance < best)
        {
            best = distance;
            hint =
                " (is '" + e.keyword + "' on line " + std::to_string(e.where.line) + " meant to be '" + keyword + "'?)";
        }
    throw InputError(where_.file, where_.line,
                     "missing keyword '" + keyword + "' in dictionary '" + name_ + "'" + hint);
}

std::string Dictionary::foundText(const std::string& keyword) const { return foundValue(entry(keyword)); }

const Dictionary& Dictionary::subDict(const std::string& keyword) const
{
    const Entry& found = entry(keyword);
    if (!found.isDict()) fail(keyword, "expected a dictionary { ... }, " + foundValue(found));
    return *found.dict;
}

std::vector<std::string> Dictionary::keys() const
{
    std::vector<std::string> keys;
    for (const Entry& entry : entries_) keys.push_back(entry.keyword);
    return keys;
}

void Dictionary::fail(const std::string& keyword, const std::string& message) const
{
    if (keyword.empty()) throw InputError(where_.file, where_.line, "dictionary '" + name_ + "': " + message);
    const Entry* entry = lookup(keyword);
    const SourcePosition& at = entry ? entry->where : where_;
    throw InputError(at.file, at.line, "keyword '" + keyword + "': " + message);
}

void Dictionary::warn(const std::string& keyword, const std::string& message) const
{
    if (keyword.empty()) return warnInput(where_.file, where_.line, "dictionary '" + name_ + "': " + message);
    const Entry* entry = lookup(keyword);
    const SourcePosition& at = entry ? entry->where : where_;
    warnInput(at.file, at.line, "keyword '" + keyword + "': " + message);
}

namespace {
int warningsGiven = 0;
}

void warnInput(const std::string& file, int line, const std::string& message)
{
    ++warningsGiven;
    std::cerr << "Warning: " << located(file, line, message) << std::endl;
}

int inputWarningCount() { return warningsGiven; }

void Dictionary::set(const std::string& keyword, const std::string& valueText)
{
    // Line 0: messages about values set in code name the file but no line.
    Dictionary parsed = DictionaryParser::parseText(keyword + " " + valueText + ";", where_.file, 0, this);
    if (parsed.entries_.size() != 1 || parsed.entries_.front().keyword != keyword)
    {
        throw InputError(where_.file, 0, "cannot set keyword '" + keyword + "' to '" + valueText + "'");
    }
    Entry entry = parsed.entries_.front();
    if (entry.isDict())
        entry.dict = std::make_shared<Dictionary>(DictionaryParser::renamed(*entry.dict, name_ + "/" + keyword));
    add(std::move(entry));
}

// ---------------------------------------------------------------------------------------------
// Typed reads

namespace {

// How get<T> reads its single token.
template<class T>
struct Value;

template<>
struct Value<double>
{
    static constexpr const char* expected = "a number";
    static std::optional<double> from(const Token& token, bool& outOfRange)
    {
        if (token.type != Token::Type::number) return std::nullopt;
        return toNumber<double>(token.text, outOfRange);
    }
};

template<class I>
struct IntegerValue
{
    static constexpr const char* expected = "an integer";
    static std::optional<I> from(const Token& token, bool& outOfRange)
    {
        if (token.type != Token::Type::number || !isInteger(token.text)) return std::nullopt;
        return toNumber<I>(token.text, outOfRange);
    }
};
template<>
struct Value<int> : IntegerValue<int>
{};
template<>
struct Value<long> : IntegerValue<long>
{};

template<>
struct Value<bool>
{
    static constexpr const char* expected = "a switch (true/false, on/off, yes/no)";
    static std::optional<bool> from(const Token& token, bool&)
    {
        if (token.type != Token::Type::word) return std::nullopt;
        const std::string& w = token.text;
        if (w == "true" || w == "on" || w == "yes") return true;
        if (w == "false" || w == "off" || w == "no") return false;
        return std::nullopt;
    }
};

template<>
struct Value<std::string>
{
    static constexpr const char* expected = "a word or a quoted string";
    static std::optional<std::string> from(const Token& token, bool&)
    {
        if (token.type != Token::Type::word && token.type != Token::Type::string) return std::nullopt;
        return token.text;
    }
};

const Token& singleToken(const Dictionary& dict, const std::string& keyword, const std::string& expected)
{
    const Entry& entry = dict.entry(keyword);
    if (entry.isDict() || entry.tokens.size() != 1)
        dict.fail(keyword, "expected " + expected + ", " + foundValue(entry));
    return entry.tokens.front();
}

const Entry& primitiveEntry(const Dictionary& dict, const std::string& keyword, const std::string& expected)
{
    const Entry& entry = dict.entry(keyword);
    if (entry.isDict()) dict.fail(keyword, "expected " + expected + ", found a dictionary");
    return entry;
}

// One past the `)` matching the `(` at `begin`, or begin + 1 if tokens[begin] is not `(`.
std::size_t groupEnd(const std::vector<Token>& tokens, std::size_t begin)
{
    if (!isPunct(&tokens[begin], '(')) return begin + 1;
    int depth = 0;
    for (std::size_t i = begin; i < tokens.size(); ++i)
    {
        if (isPunct(&tokens[i], '(')) ++depth;
        if (isPunct(&tokens[i], ')') && --depth == 0) return i + 1;
    }
    return tokens.size();
}

// `1 [m]`, `[0 1 0 0 0 0 0] 1`, `(1 2) [m]`: a unit or a dimension set beside a value.
bool hasUnit(const std::vector<Token>& tokens)
{
    if (tokens.empty()) return false;
    if (isPunct(&tokens[0], '[')) return true;
    const std::size_t after = groupEnd(tokens, 0);
    return after < tokens.size() && isPunct(&tokens[after], '[');
}

// For reads that take the bare SI number only.
void refuseUnit(const Dictionary& dict, const std::string& keyword, const std::string& expected)
{
    const Entry& entry = dict.entry(keyword);
    if (!entry.isDict() && hasUnit(entry.tokens))
    {
        throw InputError(entry.where.file, entry.where.line,
                         "keyword '" + keyword + "' takes no unit: expected " + expected + ", " + foundValue(entry));
    }
}

// The numbers of `( n n ... )` when that is exactly tokens[begin, end).
std::optional<std::vector<double>> numbersIn(const std::vector<Token>& tokens, std::size_t begin, std::size_t end)
{
    if (end < begin + 2 || !isPunct(&tokens[begin], '(') || !isPunct(&tokens[end - 1], ')')) return std::nullopt;
    std::vector<double> numbers;
    for (std::size_t i = begin + 1; i + 1 < end; ++i)
    {
        bool outOfRange = false;
        const std::optional<double> number = Value<double>::from(tokens[i], outOfRange);
        if (!number) return std::nullopt;
        numbers.push_back(*number);
    }
    return numbers;
}

// OpenFOAM's optional size before a list, `3(a b c)`.
std::optional<long> sizePrefix(const std::vector<Token>& tokens)
{
    if (tokens.size() < 2 || !isPunct(&tokens[1], '(') || tokens[0].type != Token::Type::number) return std::nullopt;
    bool outOfRange = false;
    return Value<long>::from(tokens[0], outOfRange);
}

void checkSize(const Dictionary& dict, const std::string& keyword, std::optional<long> declared, std::size_t actual)
{
    if (declared && *declared != static_cast<long>(actual))
    {
        dict.fail(keyword, "the list size " + std::to_string(*declared) + " does not match its " +
                               std::to_string(actual) + " elements");
    }
}

std::string vectorPattern(std::size_t n)
{
    if (n == 2) return "(x y)";
    if (n == 3) return "(x y z)";
    return "(" + std::to_string(n) + " numbers)";
}

std::string componentCount(std::size_t n) { return std::to_string(n) + (n == 1 ? " number" : " numbers"); }

} // namespace

template<class T>
T Dictionary::get(const std::string& keyword) const
{
    refuseUnit(*this, keyword, Value<T>::expected);
    const Token& token = singleToken(*this, keyword, Value<T>::expected);
    bool outOfRange = false;
    if (std::optional<T> value = Value<T>::from(token, outOfRange)) return *value;
    fail(keyword, std::string(outOfRange ? "out of range for " : "expected ") + Value<T>::expected + ", found '" +
                      shown(token) + "'" + macroOrigin({token}, entry(keyword).where.file));
}

template<class T>
T Dictionary::getOrDefault(const std::string& keyword, const T& deflt) const
{
    return found(keyword) ? get<T>(keyword) : deflt;
}

template double Dictionary::get<double>(const std::string&) const;
template int Dictionary::get<int>(const std::string&) const;
template long Dictionary::get<long>(const std::string&) const;
template bool Dictionary::get<bool>(const std::string&) const;
template std::string Dictionary::get<std::string>(const std::string&) const;
template double Dictionary::getOrDefault<double>(const std::string&, const double&) const;
template int Dictionary::getOrDefault<int>(const std::string&, const int&) const;
template long Dictionary::getOrDefault<long>(const std::string&, const long&) const;
template bool Dictionary::getOrDefault<bool>(const std::string&, const bool&) const;
template std::string Dictionary::getOrDefault<std::string>(const std::string&, const std::string&) const;

std::vector<double> Dictionary::getNumbers(const std::string& keyword, std::size_t n) const
{
    const std::string expected = "a vector of " + componentCount(n) + " " + vectorPattern(n);
    const Entry& entry = primitiveEntry(*this, keyword, expected);
    refuseUnit(*this, keyword, expected);
    const std::optional<std::vector<double>> numbers = numbersIn(entry.tokens, 0, entry.tokens.size());
    if (!numbers || numbers->size() != n) fail(keyword, "expected " + expected + ", " + foundValue(entry));
    return *numbers;
}

std::vector<double> Dictionary::getScalarList(const std::string& keyword) const
{
    const std::string expected = "a list of numbers (a b c ...)";
    const Entry& entry = primitiveEntry(*this, keyword, expected);
    const std::optional<long> declared = sizePrefix(entry.tokens);
    const std::optional<std::vector<double>> numbers = numbersIn(entry.tokens, declared ? 1 : 0, entry.tokens.size());
    if (!numbers) fail(keyword, "expected " + expected + ", " + foundValue(entry));
    checkSize(*this, keyword, declared, numbers->size());
    return *numbers;
}

std::vector<std::vector<double>> Dictionary::getVectorList(const std::string& keyword, std::size_t n) const
{
    const std::string expected = "a list of vectors (" + vectorPattern(n) + " ...)";
    const Entry& entry = primitiveEntry(*this, keyword, expected);
    const std::vector<Token>& tokens = entry.tokens;
    const std::optional<long> declared = sizePrefix(tokens);
    const std::size_t begin = declared ? 1 : 0;
    if (begin >= tokens.size() || !isPunct(&tokens[begin], '(') || groupEnd(tokens, begin) != tokens.size())
    {
        fail(keyword, "expected " + expected + ", " + foundValue(entry));
    }
    std::vector<std::vector<double>> vectors;
    for (std::size_t i = begin + 1; i + 1 < tokens.size(); i = groupEnd(tokens, i))
    {
        const std::optional<std::vector<double>> numbers = numbersIn(tokens, i, groupEnd(tokens, i));
        if (!numbers || numbers->size() != n)
        {
            throw InputError(tokens[i].where.file, tokens[i].where.line,
                             "keyword '" + keyword + "': element " + std::to_string(vectors.size()) + ": expected " +
                                 componentCount(n) + " " + vectorPattern(n) + ", found '" +
                                 shown(tokens, i, groupEnd(tokens, i)) + "'");
        }
        vectors.push_back(*numbers);
    }
    checkSize(*this, keyword, declared, vectors.size());
    return vectors;
}

// ---------------------------------------------------------------------------------------------
// Physical quantities

namespace {

// SI value = (the number as written, its decimal exponent raised by decimalShift) * multiply / divide:
// a power of ten moves the exponent of the text, so `1e-3 [cm/s]` reads as the double `1e-5` does.
struct Unit
{
    const char* name;
    Dimension dimension;
    int decimalShift = 0;
    double multiply = 1.0;
    double divide = 1.0;
};

constexpr double foot = 0.3048; // the international foot and inch, exact by definition
constexpr double inch = 0.0254;
constexpr double minute = 60.0;
constexpr double hour = 3600.0;
constexpr double day = 86400.0;
constexpr double year = 365.25 * day; // the Julian year, 31557600 s
constexpr double darcy = 9.869233e-13;
constexpr double millidarcy = 9.869233e-16;

// In the order messages and the README list them, SI first.
const std::vector<Unit>& unitTable()
{
    using D = Dimension;
    static const std::vector<Unit> table{
        {"m", D::length},
        {"cm", D::length, -2},
        {"mm", D::length, -3},
        {"km", D::length, 3},
        {"ft", D::length, 0, foot},
        {"in", D::length, 0, inch},
        {"m/s", D::velocity},
        {"cm/s", D::velocity, -2},
        {"mm/s", D::velocity, -3},
        {"m/min", D::velocity, 0, 1.0, minute},
        {"m/h", D::velocity, 0, 1.0, hour},
        {"m/day", D::velocity, 0, 1.0, day},
        {"m/d", D::velocity, 0, 1.0, day},
        {"ft/s", D::velocity, 0, foot},
        {"ft/day", D::velocity, 0, foot, day},
        {"ft/d", D::velocity, 0, foot, day},
        {"m2", D::area},
        {"cm2", D::area, -4},
        {"mm2", D::area, -6},
        {"darcy", D::area, 0, darcy},
        {"mD", D::area, 0, millidarcy},
        {"kg/m3", D::density},
        {"g/cm3", D::density, 3},
        {"t/m3", D::density, 3},
        {"Pa", D::pressure},
        {"kPa", D::pressure, 3},
        {"MPa", D::pressure, 6},
        {"GPa", D::pressure, 9},
        {"bar", D::pressure, 5},
        {"Pa.s", D::dynamicViscosity},
        {"mPa.s", D::dynamicViscosity, -3},
        {"cP", D::dynamicViscosity, -3},
        {"s", D::time},
        {"min", D::time, 0, minute},
        {"h", D::time, 0, hour},
        {"day", D::time, 0, day},
        {"d", D::time, 0, day},
        {"year", D::time, 0, year},
        {"m/s2", D::acceleration},
        {"cm/s2", D::acceleration, -2},
        {"ft/s2", D::acceleration, 0, foot},
    };
    return table;
}

const Unit* findUnit(const std::string& name)
{
    for (const Unit& unit : unitTable())
        if (name == unit.name) return &unit;
    return nullptr;
}

// What a unit or a dimension set found in place of another is called: "a length".
const char* plainName(const std::array<int, 7>& exponents)
{
    using D = Dimension;
    for (const Dimension& d : {D::dimensionless, D::length, D::area, D::velocity, D::time, D::acceleration, D::density,
                               D::pressure, D::dynamicViscosity})
        if (d.exponents == exponents) return d.name;
    return nullptr;
}

std::string listed(const std::vector<std::string>& words)
{
    std::string text;
    for (const std::string& word : words) text += (text.empty() ? "" : ", ") + word;
    return text;
}

std::string exponentsText(const std::array<int, 7>& exponents)
{
    std::string text;
    for (const int e : exponents) text += (text.empty() ? "[" : " ") + std::to_string(e);
    return text + "]";
}

// `number` (the text of a number token) in SI units, or nullopt when that is out of range.
std::optional<double> inSI(const std::string& number, const Unit* unit)
{
    std::string text = number;
    if (unit && unit->decimalShift != 0)
    {
        const std::size_t e = std::min(text.find_first_of("eE"), text.size());
        std::string digits = e < text.size() ? text.substr(e + 1) : "0";
        if (digits[0] == '+') digits.erase(0, 1);
        long exponent = 0;
        const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), exponent);
        if (error != std::errc() || end != digits.data() + digits.size() || std::abs(exponent) > 100000)
            return std::nullopt; // beyond any double's exponent, whatever the mantissa
        text = text.substr(0, e) + "e" + std::to_string(exponent + unit->decimalShift);
    }
    bool outOfRange = false;
    std::optional<double> value = toNumber<double>(text, outOfRange);
    if (!value) return std::nullopt;
    if (unit) *value = *value * unit->multiply / unit->divide;
    if (!std::isfinite(*value)) return std::nullopt;
    return value;
}

// An entry `value`, `value [unit]` or `[dimension set] value` in SI units: one number for n == 0,
// else the n of a vector `(x y z)`.
std::vector<double> readQuantity(const Dictionary& dict, const std::string& keyword, std::size_t n, const Dimension& d)
{
    const Entry& entry = dict.entry(keyword);
    const std::vector<Token>& tokens = entry.tokens;
    const auto isBracket = [](const Token& t) { return isPunct(&t, '[') || isPunct(&t, ']'); };
    if (entry.isDict() || std::none_of(tokens.begin(), tokens.end(), isBracket))
        return n == 0 ? std::vector<double>{dict.get<double>(keyword)} : dict.getNumbers(keyword, n);

    const std::string found = foundValue(entry);
    int depth = 0;
    for (const Token& t : tokens)
    {
        if (isPunct(&t, '[')) ++depth;
        if (isPunct(&t, ']') && --depth < 0) dict.fail(keyword, "unexpected ']' (no matching '['), " + found);
    }
    if (depth > 0) dict.fail(keyword, "unclosed '[' (missing ']'), " + found);

    // [setBegin, setEnd): the exponents of a leading dimension set; [begin, end): the value
    std::size_t setBegin = 0, setEnd = 0, begin = 0;
    if (isPunct(&tokens[0], '['))
    {
        setBegin = 1;
        // the next bracket (balanced: there is one; a `[` nested here makes the value malformed)
        setEnd = static_cast<std::size_t>(std::find_if(tokens.begin() + 1, tokens.end(), isBracket) - tokens.begin());
        begin = setEnd + 1;
    }
    const std::size_t end = begin < tokens.size() ? groupEnd(tokens, begin) : begin;
    const Token* unit = nullptr;
    std::size_t last = end; // one past the unit's `]`, if any
    if (end + 3 == tokens.size() && isPunct(&tokens[end], '[') && tokens[end + 1].type == Token::Type::word &&
        isPunct(&tokens[end + 2], ']'))
    {
        unit = &tokens[end + 1];
        last = tokens.size();
    }
    const auto isNumberToken = [](const Token& t) { return t.type == Token::Type::number; };
    const bool value = n == 0 ? end == begin + 1 && isNumberToken(tokens[begin])
                              : end == begin + n + 2 && isPunct(&tokens[begin], '(') &&
                                    std::all_of(tokens.begin() + begin + 1, tokens.begin() + end - 1, isNumberToken);
    const bool setIsAUnit = setEnd == 2 && tokens[1].type == Token::Type::word;
    if (setIsAUnit && value && last == tokens.size() && !unit)
    {
        dict.fail(keyword, "the unit goes after the value: '" + shown(tokens, begin, end) + " [" + tokens[1].text +
                               "]', " + found);
    }
    const std::string pattern = n == 0 ? "value" : vectorPattern(n);
    if (!value || last != tokens.size() || (setEnd > 0 && unit))
    {
        dict.fail(keyword, "expected '" + pattern + "', '" + pattern + " [unit]' or '[dimension set] " + pattern +
                               "', " + found);
    }

    if (setEnd > 0)
    {
        std::vector<double> exponents;
        for (std::size_t i = setBegin; i < setEnd; ++i)
        {
            bool outOfRange = false;
            const std::optional<double> e =
                tokens[i].type == Token::Type::number ? toNumber<double>(tokens[i].text, outOfRange) : std::nullopt;
            if (!e && !outOfRange)
            {
                exponents.clear();
                break;
            }
            exponents.push_back(e ? *e : HUGE_VAL);
        }
        const std::string written = "[" + shown(tokens, setBegin, setEnd) + "]";
        if (exponents.size() != 7 && exponents.size() != 5)
        {
            dict.fail(keyword,
                      "a dimension set holds the 7 (or 5) exponents of kg m s K mol A cd, found '" + written + "'");
        }
        std::array<int, 7> integers{};
        bool same = true, integral = true;
        for (std::size_t k = 0; k < 7; ++k)
        {
            const double e = k < exponents.size() ? exponents[k] : 0.0;
            same = same && e == d.exponents[k];
            integral = integral && std::abs(e) < 100 && e == std::round(e);
            if (integral) integers[k] = static_cast<int>(e);
        }
        if (!same)
        {
            const char* name = integral ? plainName(integers) : nullptr;
            dict.fail(keyword, keyword + " is " + d.name + ": dimensions " + exponentsText(d.exponents) +
                                   "; the dimension set " + written +
                                   (name ? std::string(" is ") + name : std::string(" differs")));
        }
    }

    const Unit* known = unit ? findUnit(unit->text) : nullptr;
    if (unit)
    {
        const std::vector<std::string> valid = unitNames(d);
        const std::string bracketed = "[" + unit->text + "]";
        if (!known && valid.empty())
            dict.fail(keyword,
                      "unknown unit " + bracketed + "; " + keyword + " is dimensionless: write the number alone");
        if (!known)
        {
            // the same but for case (`md` for mD, `KPA` for kPa), else the nearest of fewer edits than letters
            const auto lower = [](std::string word) {
                for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
                return word;
            };
            const auto sameButCase = std::find_if(valid.begin(), valid.end(),
                                                  [&](const std::string& v) { return lower(v) == lower(unit->text); });
            const std::string nearest =
                sameButCase != valid.end() ? *sameButCase
                                           : nearestWord(unit->text, std::set<std::string>(valid.begin(), valid.end()));
            const bool near = !nearest.empty() && editDistance(nearest, unit->text) < unit->text.size();
            dict.fail(keyword, "unknown unit " + bracketed + (near ? "; did you mean '" + nearest + "'?" : "") +
                                   " (units of " + d.name + ": " + listed(valid) + ")");
        }
        if (known->dimension != d)
        {
            dict.fail(keyword, keyword + " is " + d.name + ": " + bracketed + " is " + known->dimension.name + "; " +
                                   (valid.empty() ? "write the number alone" : "use " + listed(valid)));
        }
    }

    std::vector<double> numbers;
    for (std::size_t i = n == 0 ? begin : begin + 1; i < (n == 0 ? end : end - 1); ++i)
    {
        const std::optional<double> number = inSI(tokens[i].text, known);
        if (!number) dict.fail(keyword, "out of range for a number, " + found);
        numbers.push_back(*number);
    }
    return numbers;
}

} // namespace

std::vector<std::string> unitNames(const Dimension& d)
{
    std::vector<std::string> names;
    for (const Unit& unit : unitTable())
        if (unit.dimension == d) names.emplace_back(unit.name);
    return names;
}

double Dictionary::getQuantity(const std::string& keyword, const Dimension& d) const
{
    return readQuantity(*this, keyword, 0, d).front();
}

double Dictionary::getQuantityOrDefault(const std::string& keyword, const Dimension& d, double deflt) const
{
    return found(keyword) ? getQuantity(keyword, d) : deflt;
}

std::vector<double> Dictionary::getVectorQuantity(const std::string& keyword, std::size_t n, const Dimension& d) const
{
    return readQuantity(*this, keyword, n, d);
}

// ---------------------------------------------------------------------------------------------

std::vector<std::pair<std::string, Dictionary>> Dictionary::getDictList(const std::string& keyword) const
{
    return DictionaryParser::parseDictList(*this, entry(keyword));
}

std::string Dictionary::getWord(const std::string& keyword, const std::set<std::string>& allowed) const
{
    const std::string valid = " (valid: " + joined(allowed) + ")";
    const Token& token = singleToken(*this, keyword, "a word" + valid);
    if (isName(&token) && allowed.count(token.text)) return token.text;
    const std::string nearest = nearestWord(token.text, allowed);
    const std::string suggestion = nearest.empty() ? "" : "; did you mean '" + nearest + "'?";
    fail(keyword, "unknown value '" + shown(token) + "'" + suggestion + valid);
}

std::string Dictionary::getWordOrDefault(const std::string& keyword, const std::set<std::string>& allowed,
                                         const std::string& deflt) const
{
    return found(keyword) ? getWord(keyword, allowed) : deflt;
}

void Dictionary::checkKeywords(const std::set<std::string>& allowed) const
{
    for (const Entry& entry : entries_)
    {
        if (allowed.count(entry.keyword) || entry.usedAsMacro) continue;
        const std::string nearest = nearestWord(entry.keyword, allowed);
        const std::string hint =
            nearest.empty() ? "; valid keywords: " + joined(allowed) : "; did you mean '" + nearest + "'?";
        throw InputError(entry.where.file, entry.where.line, "unknown keyword '" + entry.keyword + "'" + hint);
    }
}

// ---------------------------------------------------------------------------------------------

namespace {

std::size_t editDistance(const std::string& a, const std::string& b)
{
    std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        current[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
        }
        std::swap(previous, current);
    }
    return previous[b.size()];
}

} // namespace

std::string nearestWord(const std::string& word, const std::set<std::string>& candidates)
{
    constexpr std::size_t maxDistance = 3;
    std::string nearest;
    std::size_t best = maxDistance + 1;
    for (const std::string& candidate : candidates)
    {
        const std::size_t distance = editDistance(word, candidate);
        if (distance < best)
        {
            best = distance;
            nearest = candidate;
        }
    }
    return nearest;
}

} // namespace seep
