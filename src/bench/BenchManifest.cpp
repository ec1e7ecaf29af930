// SPDX-License-Identifier: BSD-3-Clause
#include <twinmcs/bench/BenchManifest.h>

#include <twinmcs/bench/BenchmarkLogWriter.h>
#include <twinmcs/io/InputError.h>

#include "TextFormat.h"

#include <ompl/util/Exception.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <dlfcn.h>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace twinmcs
{
    namespace
    {
        using nlohmann::json;
        const char *const kFormat = "twinmcs-bench/1";

        json matrixJson(const BenchManifest &m)
        {
            json scenarios = json::array();
            for (std::size_t k = 0; k < m.scenarioFiles.size(); ++k)
                scenarios.push_back({{"file", m.scenarioFiles[k]},
                                     {"name", k < m.scenarioNames.size() ? m.scenarioNames[k] : ""},
                                     {"fingerprint", k < m.scenarioFingerprints.size() ? m.scenarioFingerprints[k] : ""}});
            json params = json::object();
            for (const auto &[planner, list] : m.settings.params)
            {
                json pairs = json::array();
                for (const auto &[key, value] : list)
                    pairs.push_back({key, value});
                params[planner] = pairs;
            }
            return {{"scenarios", scenarios},
                    {"planners", m.settings.planners},
                    {"params", params},
                    {"seeds", m.settings.seeds},
                    {"seed_offset", m.settings.seedOffset},
                    {"time_limit", m.settings.timeLimit},
                    {"iterations", m.settings.iterations},
                    {"memory_limit_mb", m.settings.memoryLimitMb},
                    {"kill_after", m.settings.killAfter}};
        }

        // The value at `key` of `object`, of the type asked for, or an InputError naming file and key.
        template <typename T>
        T field(const json &object, const std::string &key, const std::string &file, const std::string &where)
        {
            const std::string path = where.empty() ? key : where + "." + key;
            if (!object.is_object() || !object.contains(key))
                throw InputError(file, path, "is missing");
            try
            {
                return object.at(key).get<T>();
            }
            catch (const json::exception &)
            {
                throw InputError(file, path, "has the wrong type");
            }
        }
    }  // namespace

    std::string BenchManifest::commandOf(const std::vector<std::string> &args)
    {
        std::string command = "twinmcs bench";
        for (const std::string &word : args)
        {
            command += " ";
            if (!word.empty() && word.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                        "0123456789_-+=.,/:@%") == std::string::npos)
            {
                command += word;
                continue;
            }
            command += "'";
            for (const char c : word)
                command += c == '\'' ? std::string("'\\''") : std::string(1, c);
            command += "'";
        }
        return command;
    }

    std::string BenchManifest::fingerprint(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw ompl::Exception("BenchManifest", "cannot read " + path);
        std::uint64_t hash = 0xcbf29ce484222325ULL;
        std::uint64_t size = 0;
        char buffer[65536];
        while (in.read(buffer, sizeof buffer) || in.gcount() > 0)
        {
            const std::streamsize n = in.gcount();
            for (std::streamsize i = 0; i < n; ++i)
            {
                hash ^= static_cast<unsigned char>(buffer[i]);
                hash *= 0x100000001b3ULL;
            }
            size += static_cast<std::uint64_t>(n);
        }
        char hex[17];
        std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
        return std::string("fnv1a64:") + hex + ":" + std::to_string(size);
    }

    BenchManifest BenchManifest::describe(const BenchMatrix &matrix, const BenchShard &shard)
    {
        BenchManifest m;
        const BenchmarkLogHeader header = BenchmarkLogHeader::forThisMachine();
        m.twinmcsVersion = header.twinmcsVersion;
        m.omplVersion = header.omplVersion;
        // The executable, and the shared library of this code when it is not linked into the executable.
        m.executable = fingerprint("/proc/self/exe");
        Dl_info info{};
        if (::dladdr(reinterpret_cast<void *>(&BenchManifest::fingerprint), &info) != 0 && info.dli_fname != nullptr &&
            std::string(info.dli_fname).find(".so") != std::string::npos)
            m.executable += " " + fingerprint(info.dli_fname);
        m.host = header.host;
        m.cpuInfo = header.cpuInfo;
        m.startTime = header.startTime;
        m.scenarioFiles = matrix.scenarioFiles();
        for (std::size_t k = 0; k < matrix.scenarios().size(); ++k)
        {
            m.scenarioNames.push_back(matrix.scenarios()[k].name());
            m.scenarioFingerprints.push_back(fingerprint(matrix.scenarioFiles()[k]));
        }
        m.settings = matrix.settings();
        m.shard = shard;
        for (const RunSpec &spec : shard.select(matrix.specs()))
            m.runs.push_back(runId(spec));
        return m;
    }

    std::string BenchManifest::json() const
    {
        nlohmann::json j = {{"format", kFormat},
                            {"twinmcs_version", twinmcsVersion},
                            {"ompl_version", omplVersion},
                            {"executable", executable},
                            {"host", host},
                            {"cpu_info", cpuInfo},
                            {"start_time", startTime},
                            {"args", args},
                            {"jobs", jobs},
                            {"matrix", matrixJson(*this)},
                            {"shard", {{"index", shard.index()}, {"count", shard.count()}}},
                            {"runs", runs}};
        if (!mergedFrom.empty())
            j["merged_from"] = mergedFrom;
        return j.dump(2) + "\n";
    }

    BenchManifest BenchManifest::read(const std::string &path)
    {
        std::ifstream in(path);
        if (!in)
            throw InputError(path, "", "cannot be read");
        std::stringstream text;
        text << in.rdbuf();
        nlohmann::json j;
        try
        {
            j = nlohmann::json::parse(text.str());
        }
        catch (const nlohmann::json::exception &e)
        {
            throw InputError(path, "", std::string("is not JSON: ") + e.what());
        }
        if (field<std::string>(j, "format", path, "") != kFormat)
            throw InputError(path, "format", std::string("must be \"") + kFormat + "\"");
        BenchManifest m;
        m.twinmcsVersion = field<std::string>(j, "twinmcs_version", path, "");
        m.omplVersion = field<std::string>(j, "ompl_version", path, "");
        m.executable = field<std::string>(j, "executable", path, "");
        m.host = field<std::string>(j, "host", path, "");
        m.cpuInfo = field<std::string>(j, "cpu_info", path, "");
        m.startTime = field<std::string>(j, "start_time", path, "");
        m.args = field<std::vector<std::string>>(j, "args", path, "");
        m.jobs = field<unsigned>(j, "jobs", path, "");
        const nlohmann::json matrix = field<nlohmann::json>(j, "matrix", path, "");
        const nlohmann::json scenarios = field<nlohmann::json>(matrix, "scenarios", path, "matrix");
        if (!scenarios.is_array())
            throw InputError(path, "matrix.scenarios", "must be an array");
        for (std::size_t k = 0; k < scenarios.size(); ++k)
        {
            const std::string where = "matrix.scenarios[" + std::to_string(k) + "]";
            m.scenarioFiles.push_back(field<std::string>(scenarios[k], "file", path, where));
            m.scenarioNames.push_back(field<std::string>(scenarios[k], "name", path, where));
            m.scenarioFingerprints.push_back(field<std::string>(scenarios[k], "fingerprint", path, where));
        }
        m.settings.planners = field<std::vector<std::string>>(matrix, "planners", path, "matrix");
        const nlohmann::json params = field<nlohmann::json>(matrix, "params", path, "matrix");
        if (!params.is_object())
            throw InputError(path, "matrix.params", "must be an object");
        for (const auto &[planner, list] : params.items())
        {
            try
            {
                for (const auto &pair : list)
                    m.settings.params[planner].emplace_back(pair.at(0).get<std::string>(), pair.at(1).get<std::string>());
            }
            catch (const nlohmann::json::exception &)
            {
                throw InputError(path, "matrix.params." + planner, "must be a list of [KEY, VALUE] pairs of text");
            }
        }
        m.settings.seeds = field<unsigned long>(matrix, "seeds", path, "matrix");
        m.settings.seedOffset = field<unsigned long>(matrix, "seed_offset", path, "matrix");
        m.settings.timeLimit = field<double>(matrix, "time_limit", path, "matrix");
        m.settings.iterations = field<unsigned long>(matrix, "iterations", path, "matrix");
        m.settings.memoryLimitMb = field<double>(matrix, "memory_limit_mb", path, "matrix");
        m.settings.killAfter = field<double>(matrix, "kill_after", path, "matrix");
        const nlohmann::json shard = field<nlohmann::json>(j, "shard", path, "");
        try
        {
            m.shard = BenchShard(field<std::size_t>(shard, "index", path, "shard"),
                                 field<std::size_t>(shard, "count", path, "shard"));
        }
        catch (const InputError &)
        {
            throw;
        }
        catch (const std::exception &e)
        {
            throw InputError(path, "shard", e.what());
        }
        m.runs = field<std::vector<std::string>>(j, "runs", path, "");
        if (j.contains("merged_from"))
            m.mergedFrom = field<std::vector<std::string>>(j, "merged_from", path, "");
        return m;
    }

    std::string BenchManifest::matrixDifference(const BenchManifest &other, const std::string &thisName,
                                                const std::string &otherName) const
    {
        const nlohmann::json here = matrixJson(*this), there = matrixJson(other);
        const auto show = [](const nlohmann::json &value) {
            return value.is_number_float() ? formatShortest(value.get<double>()) : value.dump();
        };
        for (const char *key : {"scenarios", "planners", "params", "seeds", "seed_offset", "time_limit", "iterations",
                                "memory_limit_mb", "kill_after"})
            if (here.at(key) != there.at(key))
                return std::string(key) + " is " + show(here.at(key)) + " " + thisName + " and " + show(there.at(key)) +
                       " " + otherName;
        return "";
    }

    std::string BenchManifest::binaryDifference(const BenchManifest &other) const
    {
        if (twinmcsVersion != other.twinmcsVersion)
            return "twinmcs version " + twinmcsVersion + " here and " + other.twinmcsVersion + " there";
        if (omplVersion != other.omplVersion)
            return "OMPL version " + omplVersion + " here and " + other.omplVersion + " there";
        if (executable != other.executable)
            return "the twinmcs executable differs (" + executable + " here, " + other.executable + " there)";
        return "";
    }
}  // namespace twinmcs
