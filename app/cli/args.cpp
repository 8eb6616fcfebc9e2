#include "cli/args.h"

#include "common/error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace tofmpi::cli {

Args::Args(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary))
{
    flag("help", "show this help and exit");
}

Args& Args::option(const std::string& name, const std::string& valueName, const std::string& help,
                   const std::string& defaultValue)
{
    opts_.push_back({name, valueName, help, defaultValue, false});
    return *this;
}

Args& Args::flag(const std::string& name, const std::string& help)
{
    opts_.push_back({name, "", help, "", true});
    return *this;
}

Args& Args::positional(const std::string& name, const std::string& help, bool required)
{
    pos_.push_back({name, help, required});
    return *this;
}

Args& Args::positionalList(const std::string& name, const std::string& help, bool required)
{
    pos_.push_back({name, help, required, true});
    return *this;
}

std::vector<std::string> Args::positionalValues(const std::string& name) const
{
    if (!pos_.empty() && pos_.back().repeats && pos_.back().name == name)
        return listValues_;
    return {};
}

Args& Args::epilog(const std::string& text)
{
    epilog_ = text;
    return *this;
}

const Args::Opt* Args::find(const std::string& name) const
{
    for (const auto& o : opts_)
        if (o.name == name)
            return &o;
    return nullptr;
}

bool Args::parse(const std::vector<std::string>& argv)
{
    std::size_t nextPos = 0;
    bool onlyPositionals = false;
    for (std::size_t i = 0; i < argv.size(); ++i) {
        const std::string& a = argv[i];
        if (!onlyPositionals && a == "--") {
            onlyPositionals = true;
            continue;
        }
        if (!onlyPositionals && a.size() > 2 && a.rfind("--", 0) == 0) {
            std::string name = a.substr(2), value;
            bool inlineValue = false;
            if (const auto eq = name.find('='); eq != std::string::npos) {
                value = name.substr(eq + 1);
                name = name.substr(0, eq);
                inlineValue = true;
            }
            const Opt* o = find(name);
            if (!o)
                throwUsageError(command_ + ": unknown option --" + name + " (see " + command_ +
                                " --help)");
            if (o->isFlag) {
                if (inlineValue)
                    throwUsageError(command_ + ": option --" + name + " takes no value");
                values_[name] = "1";
                if (name == "help") {
                    std::cout << helpText();
                    return false;
                }
                continue;
            }
            if (!inlineValue) {
                if (i + 1 >= argv.size())
                    throwUsageError(command_ + ": option --" + name + " needs a value (" +
                                    o->valueName + ")");
                value = argv[++i];
            }
            values_[name] = value;
            repeated_[name].push_back(value);
            continue;
        }
        if (!onlyPositionals && a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])))
            throwUsageError(command_ + ": unknown option " + a + " (options are --long; see " +
                            command_ + " --help)");
        if (nextPos >= pos_.size() && !(nextPos > 0 && pos_[nextPos - 1].repeats))
            throwUsageError(command_ + ": unexpected argument '" + a + "'");
        if (nextPos >= pos_.size() || pos_[nextPos].repeats) {
            if (nextPos < pos_.size()) {
                posValues_[pos_[nextPos].name] = a;
                ++nextPos;
            }
            listValues_.push_back(a);
            continue;
        }
        posValues_[pos_[nextPos++].name] = a;
    }
    for (std::size_t k = nextPos; k < pos_.size(); ++k)
        if (pos_[k].required)
            throwUsageError(command_ + ": missing " + pos_[k].name + " (see " + command_ + " --help)");
    return true;
}

std::string Args::helpText() const
{
    std::ostringstream os;
    os << "Usage: " << command_;
    for (const auto& p : pos_)
        os << (p.required ? " " : " [") << p.name << (p.repeats ? "..." : "") << (p.required ? "" : "]");
    os << " [options]\n\n" << summary_ << "\n";
    if (!pos_.empty()) {
        os << "\nArguments:\n";
        for (const auto& p : pos_)
            os << "  " << p.name << std::string(p.name.size() < 26 ? 26 - p.name.size() : 1, ' ')
               << p.help << "\n";
    }
    os << "\nOptions:\n";
    // A help of several lines goes on under the first one, in the description column.
    auto indented = [](const std::string& help) {
        std::string out;
        for (const char c : help) {
            out += c;
            if (c == '\n')
                out += std::string(28, ' ');
        }
        return out;
    };
    for (const auto& o : opts_) {
        std::string left = "--" + o.name + (o.isFlag ? "" : " " + o.valueName);
        os << "  " << left << std::string(left.size() < 26 ? 26 - left.size() : 1, ' ') << indented(o.help);
        if (!o.def.empty())
            os << " (default " << o.def << ")";
        os << "\n";
    }
    if (!epilog_.empty())
        os << "\n" << epilog_ << "\n";
    return os.str();
}

bool Args::has(const std::string& name) const { return values_.count(name) > 0; }

void Args::preset(const std::string& name, const std::string& value)
{
    if (!find(name))
        throwUsageError(command_ + ": a preset names the unknown option --" + name);
    if (!values_.count(name))
        values_[name] = value;
}

std::vector<std::string> Args::all(const std::string& name) const
{
    const auto it = repeated_.find(name);
    return it == repeated_.end() ? std::vector<std::string>{} : it->second;
}

std::string Args::str(const std::string& name) const
{
    if (auto it = values_.find(name); it != values_.end())
        return it->second;
    const Opt* o = find(name);
    return o ? o->def : std::string();
}

std::string Args::positionalValue(const std::string& name) const
{
    auto it = posValues_.find(name);
    return it == posValues_.end() ? std::string() : it->second;
}

double Args::real(const std::string& name) const
{
    const std::string s = str(name);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || end == s.c_str() || *end || errno == ERANGE || !std::isfinite(v))
        throwUsageError(command_ + ": --" + name + " must be a finite number, not '" + s + "'");
    return v;
}

std::optional<double> Args::optReal(const std::string& name) const
{
    if (!has(name))
        return std::nullopt;
    return real(name);
}

std::vector<double> Args::numbers(const std::string& name) const
{
    std::vector<double> out;
    std::stringstream ss(str(name));
    std::string item;
    while (std::getline(ss, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end || !std::isfinite(v))
            throwUsageError(command_ + ": --" + name + ": '" + item + "' is not a finite number");
        out.push_back(v);
    }
    return out;
}

long long Args::integer(const std::string& name, long long min, long long max) const
{
    const std::string s = str(name);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || end == s.c_str() || *end || errno == ERANGE)
        throwUsageError(command_ + ": --" + name + " must be an integer, not '" + s + "'");
    if (v < min || v > max)
        throwUsageError(command_ + ": --" + name + " must be in " + std::to_string(min) + ".." +
                        std::to_string(max) + ", not " + s);
    return v;
}

} // namespace tofmpi::cli
