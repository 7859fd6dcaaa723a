// Model metadata and the manifest (torch-free, core label, so it also runs under ASan): round
// trips, the shipped manifest, and refusals that name the key.
#include <gtest/gtest.h>

#include "core/io/errors.hpp"
#include "core/io/files.hpp"
#include "core/learn/model_meta.hpp"

namespace aeos {
namespace {

DqnModelInfo sample() {
  DqnModelInfo i;
  i.preset = "paper";
  i.features = 3, i.hidden = 32, i.heads = 1;
  i.train_n = 40, i.train_episodes = 5000, i.train_seed = 1;
  i.train_wall_s = 1180.1, i.final_loss = 0.248, i.commit = "abc1234";
  return i;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no error>";
}

TEST(ModelMeta, RoundTripsAndTheShippedManifestReads) {
  EXPECT_EQ(model_meta_from_json(model_meta_to_json(sample()), "m"), sample());
  const std::vector<ManifestEntry> list{{"a.pt", sample()}, {"b.pt", sample()}};
  EXPECT_EQ(manifest_from_json(manifest_to_json(list), "m"), list);
  const std::string path = std::string(AEOS_SOURCE_DIR) + "/assets/models/manifest.json";
  const auto shipped = manifest_from_json(parse_json_text(read_text_file(path), path), path);
  ASSERT_GE(shipped.size(), 2u);
  EXPECT_EQ(shipped[0].file, "dqn-n40.pt");
  EXPECT_EQ(shipped[0].info.train_n, 40);
}

TEST(ModelMeta, EveryTrainingSettingIsRecorded) {
  // A model trained with another penalty (or learning rate, ...) must say so: the "paper" preset
  // with other settings is not the paper's model (issue 4: never silently mixed).
  DqnModelInfo i = sample();
  i.settings.penalty = -1.0, i.settings.learning_rate = 1e-3, i.settings.scenario_case = 3;
  i.settings.batch_size = 32, i.settings.replay_capacity = 500, i.settings.gamma = 0.9;
  i.settings.epsilon0 = 0.5, i.settings.epsilon_decay = 0.99, i.settings.epsilon_min = 0.05;
  const Json j = model_meta_to_json(i);
  EXPECT_EQ(j["train"]["settings"]["penalty"], -1.0);
  EXPECT_EQ(j["train"]["settings"]["case"], 3);
  EXPECT_EQ(model_meta_from_json(j, "m"), i);
  EXPECT_NE(model_meta_from_json(j, "m"), sample());
  EXPECT_EQ(manifest_from_json(manifest_to_json({{"a.pt", i}}), "m")[0].info, i);
}

TEST(ModelMeta, BadRecordsAreRefusedNamingTheKey) {
  auto meta_error = [&](const std::function<void(Json&)>& edit) {
    Json j = model_meta_to_json(sample());
    edit(j);
    return error_of([&] { model_meta_from_json(j, "m.pt (aeos_meta)"); });
  };
  EXPECT_EQ(meta_error([](Json& j) { j["format"] = "aeos-dqn/9"; }),
            "m.pt (aeos_meta): key 'format': 'aeos-dqn/9' is not a model format this build reads (expected 'aeos-dqn/2')");
  EXPECT_EQ(meta_error([](Json& j) { j["preset"] = "fancy"; }),
            "m.pt (aeos_meta): key 'preset': unknown preset 'fancy' (known: paper)");
  EXPECT_EQ(meta_error([](Json& j) { j["features"] = 5; }),
            "m.pt (aeos_meta): key 'features': 5 node features, but preset 'paper' uses 3");
  EXPECT_NE(meta_error([](Json& j) { j["train"]["final_loss"] = -1.0; }).find("key 'train.final_loss'"), std::string::npos);
  EXPECT_NE(meta_error([](Json& j) { j["extra"] = 1; }).find("extra"), std::string::npos);
  EXPECT_EQ(meta_error([](Json& j) { j["train"]["settings"]["penalty"] = 0.5; }),
            "m.pt (aeos_meta): key 'train.settings.penalty': must lie in [-10, 0]");
  EXPECT_EQ(meta_error([](Json& j) { j["train"]["settings"]["replay"] = 10; }),
            "m.pt (aeos_meta): key 'train.settings.replay': must hold at least one batch (and at most 10^8 transitions)");
  EXPECT_NE(meta_error([](Json& j) { j["train"].erase("settings"); }).find("key 'train.settings'"), std::string::npos);
  EXPECT_NE(meta_error([](Json& j) { j["train"]["settings"].erase("lr"); }).find("key 'train.settings.lr'"),
            std::string::npos);
  EXPECT_NE(error_of([] { model_meta_from_json(Json::array(), "m"); }).find("expected a JSON object, got an array"),
            std::string::npos);

  Json two = manifest_to_json({{"a.pt", sample()}, {"a.pt", sample()}});
  EXPECT_EQ(error_of([&] { manifest_from_json(two, "man.json"); }), "man.json: key 'models[1].file': 'a.pt' is listed twice");
  Json up = manifest_to_json({{"../a.pt", sample()}});
  EXPECT_EQ(error_of([&] { manifest_from_json(up, "man.json"); }),
            "man.json: key 'models[0].file': '../a.pt' is not a plain file name (models sit beside the manifest)");
  Json wrong = manifest_to_json({{"a.pt", sample()}});
  wrong["models"][0]["seed"] = "one";
  EXPECT_NE(error_of([&] { manifest_from_json(wrong, "man.json"); }).find("key 'models[0].seed'"), std::string::npos);
}

}  // namespace
}  // namespace aeos
