// SPDX-License-Identifier: BSD-3-Clause
#include "YamlDocument.h"

#include <twinmcs/io/ScenarioError.h>
#include <twinmcs/io/ScenarioLoader.h>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <cstdio>
#include <sstream>
#include <string_view>
#include <unordered_map>

namespace twinmcs
{
    namespace
    {
        // Line and column (1-based, column in bytes) of byte offset `offset`.
        std::string locate(const std::string &text, std::size_t offset)
        {
            std::size_t line = 1;
            std::size_t lineStart = 0;
            for (std::size_t k = 0; k < offset && k < text.size(); ++k)
            {
                if (text[k] == '\n')
                {
                    ++line;
                    lineStart = k + 1;
                }
            }
            return "line " + std::to_string(line) + ", column " + std::to_string(offset - lineStart + 1);
        }

        std::string hexByte(unsigned char c)
        {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "0x%02x", static_cast<unsigned>(c));
            return buffer;
        }

        // The length of the UTF-8 sequence at text[k] (1 to 4), or 0 if it is not well-formed UTF-8.
        std::size_t utf8SequenceLength(const std::string &text, std::size_t k)
        {
            const auto byte = [&](std::size_t n) { return static_cast<unsigned char>(text[k + n]); };
            const unsigned char lead = byte(0);
            std::size_t length = 0;
            unsigned char secondMin = 0x80;
            unsigned char secondMax = 0xBF;
            if (lead >= 0xC2 && lead <= 0xDF)
                length = 2;
            else if (lead >= 0xE0 && lead <= 0xEF)
            {
                length = 3;
                if (lead == 0xE0)
                    secondMin = 0xA0;  // overlong
                if (lead == 0xED)
                    secondMax = 0x9F;  // UTF-16 surrogates
            }
            else if (lead >= 0xF0 && lead <= 0xF4)
            {
                length = 4;
                if (lead == 0xF0)
                    secondMin = 0x90;  // overlong
                if (lead == 0xF4)
                    secondMax = 0x8F;  // above U+10FFFF
            }
            else
                return 0;
            if (k + length > text.size())
                return 0;
            if (byte(1) < secondMin || byte(1) > secondMax)
                return 0;
            for (std::size_t n = 2; n < length; ++n)
                if (byte(n) < 0x80 || byte(n) > 0xBF)
                    return 0;
            // C1 control characters U+0080..U+009F (except NEL, U+0085) are not YAML printable characters.
            if (lead == 0xC2 && byte(1) <= 0x9F && byte(1) != 0x85)
                return 0;
            return length;
        }

        // Refuses anything but UTF-8 text made of YAML's printable characters, tab, LF and CR.
        void checkIsText(const std::string &text, const std::string &sourceName)
        {
            std::size_t k = 0;
            while (k < text.size())
            {
                const auto c = static_cast<unsigned char>(text[k]);
                if (c < 0x80)
                {
                    if (c == 0)
                        throw ScenarioError(sourceName, "",
                                            "not a YAML text file: NUL byte at " + locate(text, k));
                    if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F)
                        throw ScenarioError(sourceName, "",
                                            "not a YAML text file: control character " + hexByte(c) + " at " +
                                                locate(text, k));
                    ++k;
                    continue;
                }
                const std::size_t length = utf8SequenceLength(text, k);
                if (length == 0)
                    throw ScenarioError(sourceName, "",
                                        "not a YAML text file: invalid UTF-8 byte " + hexByte(c) + " at " +
                                            locate(text, k));
                k += length;
            }
        }

        bool isBlank(char c)
        {
            return c == ' ' || c == '\t';
        }

        // True if a quote or bracket at ln[i] starts a token: at the line start, or after a space, tab, '[', '{',
        // ',' or ':'.
        bool atTokenStart(std::string_view ln, std::size_t i)
        {
            if (i == 0)
                return true;
            const char p = ln[i - 1];
            return isBlank(p) || p == '[' || p == '{' || p == ',' || p == ':';
        }

        // True if ln[i] ('|' or '>') is a block scalar header: followed only by indicators [-+0-9], then blanks
        // or a comment.
        bool isBlockScalarHeader(std::string_view ln, std::size_t i)
        {
            std::size_t j = i + 1;
            while (j < ln.size() && (ln[j] == '-' || ln[j] == '+' || (ln[j] >= '0' && ln[j] <= '9')))
                ++j;
            while (j < ln.size() && isBlank(ln[j]))
                ++j;
            return j == ln.size() || ln[j] == '#';
        }

        /*
         * A lexical scan, run before yaml-cpp sees the text: yaml-cpp's parser recurses once per nesting level,
         * and its scanner keeps every token of an outermost flow collection in memory. The depth estimate is
         * conservative: the block indentation levels open on the line, plus compact indicators ("- - -"), plus
         * the open flow brackets. Quoted scalars, comments and block scalar contents are skipped.
         */
        void checkNesting(const std::string &text, const std::string &sourceName)
        {
            std::size_t flowDepth = 0;
            std::size_t flowItems = 0;
            std::size_t blockDepth = 0;
            bool inSingle = false;
            bool inDouble = false;
            bool inBlockScalar = false;
            std::size_t blockScalarParent = 0;
            std::vector<std::size_t> indents;

            const auto refuseDepth = [&](std::size_t offset) {
                throw ScenarioError(sourceName, "",
                                    "nested deeper than " + std::to_string(ScenarioLimits::maxDepth) +
                                        " levels at " + locate(text, offset));
            };

            std::size_t lineStart = 0;
            while (lineStart < text.size())
            {
                std::size_t lineEnd = text.find('\n', lineStart);
                if (lineEnd == std::string::npos)
                    lineEnd = text.size();
                std::string_view ln(text.data() + lineStart, lineEnd - lineStart);
                if (!ln.empty() && ln.back() == '\r')
                    ln.remove_suffix(1);

                std::size_t indent = 0;
                while (indent < ln.size() && ln[indent] == ' ')
                    ++indent;
                std::size_t firstText = indent;
                while (firstText < ln.size() && isBlank(ln[firstText]))
                    ++firstText;
                const bool blank = firstText == ln.size();
                const bool commentOnly = !blank && ln[firstText] == '#';

                std::size_t i = 0;
                if (inBlockScalar)
                {
                    if (blank || indent > blockScalarParent)
                    {
                        lineStart = lineEnd + 1;
                        continue;
                    }
                    inBlockScalar = false;
                }
                if (!inSingle && !inDouble && flowDepth == 0 && !blank && !commentOnly)
                {
                    const bool marker = ln.size() >= 3 && indent == 0 &&
                                        (ln.substr(0, 3) == "---" || ln.substr(0, 3) == "...") &&
                                        (ln.size() == 3 || isBlank(ln[3]));
                    if (marker)
                    {
                        indents.clear();
                        blockDepth = 0;
                        i = 3;
                    }
                    else
                    {
                        while (!indents.empty() && indents.back() >= indent)
                            indents.pop_back();
                        indents.push_back(indent);
                        i = indent;
                        std::size_t indicators = 0;
                        while (i < ln.size() && (ln[i] == '-' || ln[i] == '?' || ln[i] == ':') &&
                               (i + 1 == ln.size() || isBlank(ln[i + 1])))
                        {
                            ++indicators;
                            ++i;
                            while (i < ln.size() && isBlank(ln[i]))
                                ++i;
                        }
                        blockDepth = indents.size() + indicators;
                        if (blockDepth > ScenarioLimits::maxDepth)
                            refuseDepth(lineStart + indent);
                    }
                }

                for (; i < ln.size(); ++i)
                {
                    const char c = ln[i];
                    if (inDouble)
                    {
                        if (c == '\\')
                            ++i;
                        else if (c == '"')
                            inDouble = false;
                        continue;
                    }
                    if (inSingle)
                    {
                        if (c == '\'')
                        {
                            if (i + 1 < ln.size() && ln[i + 1] == '\'')
                                ++i;
                            else
                                inSingle = false;
                        }
                        continue;
                    }
                    if (c == '#' && (i == 0 || isBlank(ln[i - 1])))
                        break;
                    if (c == '"' && atTokenStart(ln, i))
                        inDouble = true;
                    else if (c == '\'' && atTokenStart(ln, i))
                        inSingle = true;
                    else if ((c == '[' || c == '{') && (flowDepth > 0 || atTokenStart(ln, i)))
                    {
                        ++flowDepth;
                        ++flowItems;
                        if (blockDepth + flowDepth > ScenarioLimits::maxDepth)
                            refuseDepth(lineStart + i);
                    }
                    else if ((c == ']' || c == '}') && flowDepth > 0)
                    {
                        --flowDepth;
                        if (flowDepth == 0)
                            flowItems = 0;
                    }
                    else if (c == ',' && flowDepth > 0)
                        ++flowItems;
                    else if ((c == '|' || c == '>') && flowDepth == 0 && atTokenStart(ln, i) &&
                             isBlockScalarHeader(ln, i))
                    {
                        inBlockScalar = true;
                        blockScalarParent = indent;
                        break;
                    }
                    if (flowItems > ScenarioLimits::maxFlowItems)
                        throw ScenarioError(sourceName, "",
                                            "a flow collection ([...] or {...}) has more than " +
                                                std::to_string(ScenarioLimits::maxFlowItems) +
                                                " items; write large files in block style (at " +
                                                locate(text, lineStart + i) + ")");
                }
                lineStart = lineEnd + 1;
            }
        }

        // Builds the YamlValue tree from yaml-cpp's parse events, counting every node once per path that
        // reaches it (aliases expanded) and refusing past ScenarioLimits::maxNodes.
        class TreeBuilder : public YAML::EventHandler
        {
        public:
            explicit TreeBuilder(const std::string &sourceName) : sourceName_(sourceName)
            {
            }

            std::shared_ptr<const YamlValue> root() const
            {
                return root_;
            }

            void OnDocumentStart(const YAML::Mark &mark) override
            {
                if (++documents_ > 1)
                    fail(mark, "more than one YAML document (a scenario file holds one)");
            }

            void OnDocumentEnd() override
            {
            }

            void OnNull(const YAML::Mark &mark, YAML::anchor_t anchor) override
            {
                auto value = std::make_shared<YamlValue>();
                leaf(mark, std::move(value), anchor);
            }

            void OnAlias(const YAML::Mark &mark, YAML::anchor_t anchor) override
            {
                const auto found = anchors_.find(anchor);
                if (found == anchors_.end())
                    fail(mark, "an alias refers to a node that contains it (cyclic alias)");
                count(mark, found->second.size);
                attach(found->second.value);
            }

            void OnScalar(const YAML::Mark &mark, const std::string &tag, YAML::anchor_t anchor,
                          const std::string &text) override
            {
                auto value = std::make_shared<YamlValue>();
                value->kind = YamlValue::Kind::Scalar;
                value->scalar = text;
                value->style = styleOf(tag);
                leaf(mark, std::move(value), anchor);
            }

            void OnSequenceStart(const YAML::Mark &mark, const std::string &, YAML::anchor_t anchor,
                                 YAML::EmitterStyle::value) override
            {
                open(mark, YamlValue::Kind::Sequence, anchor);
            }

            void OnSequenceEnd() override
            {
                close();
            }

            void OnMapStart(const YAML::Mark &mark, const std::string &, YAML::anchor_t anchor,
                            YAML::EmitterStyle::value) override
            {
                open(mark, YamlValue::Kind::Map, anchor);
            }

            void OnMapEnd() override
            {
                close();
            }

        private:
            struct Frame
            {
                std::shared_ptr<YamlValue> value;
                YAML::anchor_t anchor;
                std::size_t countAtStart;
            };
            struct Anchored
            {
                std::shared_ptr<const YamlValue> value;
                std::size_t size;
            };

            // yaml-cpp reports "?" for a plain scalar, "!" for a quoted one, else the resolved explicit tag.
            static YamlValue::Style styleOf(const std::string &tag)
            {
                if (tag == "?")
                    return YamlValue::Style::Plain;
                if (tag == "!")
                    return YamlValue::Style::Quoted;
                if (tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:float")
                    return YamlValue::Style::NumberTag;
                return YamlValue::Style::OtherTag;
            }

            [[noreturn]] void fail(const YAML::Mark &mark, const std::string &reason) const
            {
                const std::string where = mark.is_null() ? std::string() :
                                                           " (at line " + std::to_string(mark.line + 1) + ")";
                throw ScenarioError(sourceName_, "", reason + where);
            }

            void count(const YAML::Mark &mark, std::size_t nodes)
            {
                if (nodes > ScenarioLimits::maxNodes - nodes_)
                    fail(mark, "more than " + std::to_string(ScenarioLimits::maxNodes) +
                                   " YAML nodes once aliases are expanded (an alias bomb?)");
                nodes_ += nodes;
            }

            void leaf(const YAML::Mark &mark, std::shared_ptr<YamlValue> value, YAML::anchor_t anchor)
            {
                count(mark, 1);
                if (anchor != YAML::NullAnchor)
                    anchors_[anchor] = {value, 1};
                attach(std::move(value));
            }

            void open(const YAML::Mark &mark, YamlValue::Kind kind, YAML::anchor_t anchor)
            {
                count(mark, 1);
                auto value = std::make_shared<YamlValue>();
                value->kind = kind;
                stack_.push_back({std::move(value), anchor, nodes_ - 1});
            }

            void close()
            {
                Frame frame = std::move(stack_.back());
                stack_.pop_back();
                if (frame.anchor != YAML::NullAnchor)
                    anchors_[frame.anchor] = {frame.value, nodes_ - frame.countAtStart};
                attach(std::move(frame.value));
            }

            void attach(std::shared_ptr<const YamlValue> value)
            {
                if (stack_.empty())
                    root_ = std::move(value);
                else
                    stack_.back().value->items.push_back(std::move(value));
            }

            const std::string &sourceName_;
            std::vector<Frame> stack_;
            std::unordered_map<YAML::anchor_t, Anchored> anchors_;
            std::shared_ptr<const YamlValue> root_;
            std::size_t nodes_{0};
            int documents_{0};
        };
    }  // namespace

    std::shared_ptr<const YamlValue> parseYamlDocument(const std::string &text, const std::string &sourceName)
    {
        if (text.size() > ScenarioLimits::maxBytes)
            throw ScenarioError(sourceName, "",
                                "file too large: " + std::to_string(text.size()) + " bytes (at most " +
                                    std::to_string(ScenarioLimits::maxBytes) + ")");
        checkIsText(text, sourceName);
        checkNesting(text, sourceName);

        std::istringstream stream(text);
        TreeBuilder builder(sourceName);
        try
        {
            YAML::Parser parser(stream);
            if (!parser.HandleNextDocument(builder))
                throw ScenarioError(sourceName, "",
                                    "empty file: no YAML document (expected a mapping of scenario keys)");
            parser.HandleNextDocument(builder);
        }
        catch (const YAML::Exception &e)
        {
            std::string where;
            if (!e.mark.is_null())
                where = " at line " + std::to_string(e.mark.line + 1) + ", column " + std::to_string(e.mark.column + 1);
            throw ScenarioError(sourceName, "", "not valid YAML: " + e.msg + where);
        }
        return builder.root();
    }
}  // namespace twinmcs
