#pragma once
/// @file args.h
/// A small command-line parser for the `tofmpi` subcommands: GNU-style long options
/// (`--name value`, `--name=value`, flags), positional arguments, generated --help text, and
/// typed getters that fail with Error(Usage) naming the option.

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace tofmpi::cli {

class Args {
public:
    Args(std::string command, std::string summary);

    /// Declares an option taking a value (`valueName` shown in --help).
    Args& option(const std::string& name, const std::string& valueName, const std::string& help,
                 const std::string& defaultValue = {});
    /// Declares a flag (no value).
    Args& flag(const std::string& name, const std::string& help);
    /// Declares a positional argument.
    Args& positional(const std::string& name, const std::string& help, bool required = true);
    /// Declares the last positional as repeating: it takes every further argument (at least one
    /// when required); shown as NAME... in --help.
    Args& positionalList(const std::string& name, const std::string& help, bool required = true);
    /// Free text appended to --help.
    Args& epilog(const std::string& text);

    /// Parses; throws Error(Usage) for unknown options, missing values or positionals.
    /// Returns false if --help was given (the help text was printed to stdout).
    bool parse(const std::vector<std::string>& argv);

    std::string helpText() const;

    /// Sets an option's value unless the command line gave one (presets: explicit options win).
    void preset(const std::string& name, const std::string& value);

    bool has(const std::string& name) const;          ///< given on the command line (or preset)
    std::string str(const std::string& name) const;   ///< value or default (the last one given)
    /// Every value an option was given, in order (an option may be repeated; str() is the last).
    std::vector<std::string> all(const std::string& name) const;
    std::string positionalValue(const std::string& name) const;
    /// The values of a repeating positional, in order.
    std::vector<std::string> positionalValues(const std::string& name) const;
    double real(const std::string& name) const;       ///< finite number or Error(Usage)
    long long integer(const std::string& name, long long min, long long max) const;
    std::optional<double> optReal(const std::string& name) const;
    /// Comma-separated finite numbers ("1.5,2,3"); Error(Usage) naming the option otherwise.
    std::vector<double> numbers(const std::string& name) const;

private:
    struct Opt {
        std::string name, valueName, help, def;
        bool isFlag = false;
    };
    struct Pos {
        std::string name, help;
        bool required = true;
        bool repeats = false;
    };
    const Opt* find(const std::string& name) const;

    std::string command_, summary_, epilog_;
    std::vector<Opt> opts_;
    std::vector<Pos> pos_;
    std::map<std::string, std::string> values_;
    std::map<std::string, std::vector<std::string>> repeated_;
    std::map<std::string, std::string> posValues_;
    std::vector<std::string> listValues_; ///< of the repeating positional
};

} // namespace tofmpi::cli
