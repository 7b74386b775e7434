// The deployment files in deploy/ against the server they deploy: every YAML file parses,
// every flag and config key given to luxbound-server is one it accepts (from its --help),
// the probes ask the health service, termination outlasts the shutdown grace, the replicas
// read the database URL and password from Secrets (never a password on a command line), and
// the overlay's PodDisruptionBudget and patches are there. No cluster or Docker here: this is
// what can be checked without one.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace luxbound {
namespace {

const std::filesystem::path kDeploy = std::filesystem::path(LUXBOUND_SOURCE_DIR) / "deploy";

// The long flags of luxbound-server, from its --help.
std::set<std::string> server_flags() {
  std::set<std::string> flags;
  std::unique_ptr<FILE, int (*)(FILE*)> help(popen(LUXBOUND_SERVER_PATH " --help", "r"), pclose);
  if (!help) return flags;
  std::string text;
  std::array<char, 4096> buffer{};
  while (size_t n = fread(buffer.data(), 1, buffer.size(), help.get()))
    text.append(buffer.data(), n);
  const std::regex flag(R"(^\s+--([a-z][a-z0-9-]*))");
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, flag)) flags.insert(m[1]);
  }
  return flags;
}

std::vector<YAML::Node> documents(const std::filesystem::path& file) {
  return YAML::LoadAllFromFile(file.string());
}

// The `--name` entries of an argument list.
std::vector<std::string> flags_in(const YAML::Node& args) {
  std::vector<std::string> out;
  for (const YAML::Node& a : args) {
    const std::string s = a.as<std::string>();
    if (s.rfind("--", 0) == 0) out.push_back(s.substr(2, s.find('=') - 2));
  }
  return out;
}

// The keys of a `name = value` config file (comments and blank lines skipped).
std::vector<std::string> config_keys(const std::string& toml) {
  std::vector<std::string> keys;
  std::istringstream lines(toml);
  const std::regex key(R"(^\s*([a-z][a-z0-9-]*)\s*=)");
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, key)) keys.push_back(m[1]);
  }
  return keys;
}

YAML::Node server_container(const YAML::Node& deployment) {
  for (const YAML::Node& c : deployment["spec"]["template"]["spec"]["containers"]) {
    if (c["name"].as<std::string>() == "server") return c;
  }
  return YAML::Node();
}

double shutdown_grace_seconds(const std::string& config) {
  const std::regex grace(R"(shutdown-grace-seconds\s*=\s*([0-9.]+))");
  std::smatch m;
  return std::regex_search(config, m, grace) ? std::stod(m[1]) : 20;  // the flag's default
}

TEST(DeployManifests, EveryYamlFileParses) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kDeploy)) {
    if (entry.path().extension() != ".yaml") continue;
    ++files;
    EXPECT_NO_THROW(documents(entry.path())) << entry.path();
  }
  EXPECT_GE(files, 9);
}

TEST(DeployManifests, TheServerIsGivenOnlyFlagsAndKeysItAccepts) {
  const std::set<std::string> flags = server_flags();
  ASSERT_GT(flags.size(), 20u) << "luxbound-server --help listed too few flags";
  const YAML::Node configmap = documents(kDeploy / "k8s/configmap.yaml")[0];
  for (const std::string& key : config_keys(configmap["data"]["server.toml"].as<std::string>())) {
    EXPECT_TRUE(flags.count(key)) << "k8s/configmap.yaml: " << key;
  }
  for (const char* file : {"k8s/deployment.yaml", "k8s-replicas/deployment-patch.yaml"}) {
    const YAML::Node server = server_container(documents(kDeploy / file)[0]);
    ASSERT_TRUE(server) << file;
    for (const std::string& f : flags_in(server["args"])) {
      EXPECT_TRUE(flags.count(f)) << file << ": --" << f;
    }
  }
  for (const char* file : {"compose.yaml", "compose.replicas.yaml"}) {
    for (const auto& service : documents(kDeploy / file)[0]["services"]) {
      if (!service.second["command"] || !service.second["build"]) continue;  // not ours
      for (const std::string& f : flags_in(service.second["command"])) {
        EXPECT_TRUE(flags.count(f)) << file << ": " << service.first << ": --" << f;
      }
    }
  }
  std::ifstream example(kDeploy / "server-config.toml");
  const std::string example_text((std::istreambuf_iterator<char>(example)), {});
  for (const std::string& key : config_keys(example_text)) {
    EXPECT_TRUE(flags.count(key)) << "server-config.toml: " << key;
  }
}

TEST(DeployManifests, ProbesAskTheHealthServiceAndTerminationOutlastsTheGrace) {
  const YAML::Node deployment = documents(kDeploy / "k8s/deployment.yaml")[0];
  const YAML::Node server = server_container(deployment);
  ASSERT_TRUE(server);
  for (const char* probe : {"startupProbe", "readinessProbe", "livenessProbe"}) {
    const YAML::Node command = server[probe]["exec"]["command"];
    ASSERT_TRUE(command) << probe;
    EXPECT_EQ(command[0].as<std::string>(), "luxbound") << probe;
    EXPECT_EQ(command[1].as<std::string>(), "health") << probe;
  }
  const std::string config =
      documents(kDeploy / "k8s/configmap.yaml")[0]["data"]["server.toml"].as<std::string>();
  for (const char* file : {"k8s/deployment.yaml", "k8s-replicas/deployment-patch.yaml"}) {
    const double termination =
        documents(kDeploy / file)[0]["spec"]["template"]["spec"]["terminationGracePeriodSeconds"]
            .as<double>();
    EXPECT_GT(termination, shutdown_grace_seconds(config)) << file;
  }
}

TEST(DeployManifests, ReplicasReadTheDatabaseFromSecretsAndMayBeDisruptedOneAtATime) {
  const YAML::Node patch = documents(kDeploy / "k8s-replicas/deployment-patch.yaml")[0];
  EXPECT_GT(patch["spec"]["replicas"].as<int>(), 1);
  const YAML::Node server = server_container(patch);
  ASSERT_TRUE(server);
  std::set<std::string> from_secrets;
  for (const YAML::Node& e : server["env"]) {
    if (e["valueFrom"] && e["valueFrom"]["secretKeyRef"])
      from_secrets.insert(e["name"].as<std::string>());
    EXPECT_FALSE(e["value"] && e["name"].as<std::string>() == "PGPASSWORD") << "a literal password";
  }
  EXPECT_TRUE(from_secrets.count("PGPASSWORD"));
  const std::vector<std::string> args = [&] {
    std::vector<std::string> v;
    for (const YAML::Node& a : server["args"]) v.push_back(a.as<std::string>());
    return v;
  }();
  const auto store = std::find(args.begin(), args.end(), "--store");
  ASSERT_NE(store, args.end());
  ASSERT_NE(store + 1, args.end());
  EXPECT_EQ(store[1], "$(LUXBOUND_STORE)");
  EXPECT_TRUE(from_secrets.count("LUXBOUND_STORE"));
  // compose: no password in the URL; libpq's password file from a Docker secret.
  for (const auto& service : documents(kDeploy / "compose.replicas.yaml")[0]["services"]) {
    if (!service.second["command"] || !service.second["build"]) continue;
    for (const YAML::Node& a : service.second["command"]) {
      const std::string s = a.as<std::string>();
      const std::string scheme = "postgresql://";
      if (s.rfind(scheme, 0) != 0) continue;
      const std::string user = s.substr(scheme.size(), s.find('@') - scheme.size());
      EXPECT_EQ(user.find(':'), std::string::npos) << "a password in " << s;
    }
    EXPECT_TRUE(service.second["environment"]["PGPASSFILE"]) << service.first;
  }
  const YAML::Node pdb = documents(kDeploy / "k8s-replicas/pdb.yaml")[0];
  EXPECT_EQ(pdb["kind"].as<std::string>(), "PodDisruptionBudget");
  EXPECT_EQ(pdb["spec"]["maxUnavailable"].as<int>(), 1);
  const YAML::Node kustomization = documents(kDeploy / "k8s-replicas/kustomization.yaml")[0];
  for (const YAML::Node& r : kustomization["resources"]) {
    EXPECT_TRUE(std::filesystem::exists(kDeploy / "k8s-replicas" / r.as<std::string>())) << r;
  }
  for (const YAML::Node& p : kustomization["patches"]) {
    if (p["path"]) {
      EXPECT_TRUE(std::filesystem::exists(kDeploy / "k8s-replicas" / p["path"].as<std::string>()));
    }
  }
}

}  // namespace
}  // namespace luxbound
