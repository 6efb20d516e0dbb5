// Model files whose tensors do not fit the network they claim to be: written with LibTorch's own
// archive API, so the files are exactly what a foreign or edited model would look like.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <filesystem>
#include <string>
#include <unistd.h>

#include "urabench/core/error.hpp"
#include "urabench/segmentation/segmentation_model.hpp"

namespace {

namespace fs = std::filesystem;
using urabench::core::InputError;
using namespace urabench::segmentation;

// Copies `in` into `out` recursively; `edit(path, tensor)` may replace each tensor (path: the
// dotted name, e.g. "head.weight").
template <class Edit>
void copy_archive(torch::serialize::InputArchive& in, torch::serialize::OutputArchive& out, const std::string& prefix,
                  const Edit& edit) {
  for (const std::string& key : in.keys()) {
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    torch::Tensor tensor;
    torch::serialize::InputArchive child;
    c10::IValue value;
    if (in.try_read(key, tensor)) {
      out.write(key, edit(path, tensor));
    } else if (in.try_read(key, child)) {
      torch::serialize::OutputArchive child_out;
      copy_archive(child, child_out, path, edit);
      out.write(key, child_out);
    } else {
      ASSERT_TRUE(in.try_read(key, value)) << path;
      out.write(key, value);
    }
  }
}

class ForeignModelFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("urabench_seg_tensors_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A model file of `architecture` whose tensors pass through `edit`.
  template <class Edit>
  fs::path edited_model(Architecture architecture, const std::string& name, const Edit& edit) {
    ModelConfig c;
    c.architecture = architecture;
    c.encoder_depth = 18;
    c.input_size = 64;
    const fs::path original = dir_ / (name + ".orig.pt"), edited = dir_ / (name + ".pt");
    SegmentationModel::create(c, 1, "cpu").save(original);
    torch::serialize::InputArchive in;
    in.load_from(original.string());
    torch::serialize::OutputArchive out;
    copy_archive(in, out, "", edit);
    out.save_to(edited.string());
    return edited;
  }
  fs::path dir_;
};

TEST_F(ForeignModelFiles, AnUneditedCopyLoads) {
  // The copy itself is faithful, so the refusals below are caused by the edits alone.
  const fs::path f = edited_model(Architecture::unet, "same", [](const std::string&, const torch::Tensor& t) { return t; });
  EXPECT_NO_THROW(SegmentationModel::load(f, "cpu"));
}

TEST_F(ForeignModelFiles, AnotherClassCountIsAnInputErrorNamingTheFileAndTheHead) {
  for (Architecture a : {Architecture::unet, Architecture::deeplabv3plus}) {
    // Three output classes instead of two: the head's first dimension.
    const fs::path f = edited_model(a, std::string(to_string(a)) + "3", [](const std::string& path, const torch::Tensor& t) {
      if (path != "head.weight" && path != "head.bias") return t;
      std::vector<int64_t> sizes = t.sizes().vec();
      sizes[0] = 3;
      return torch::zeros(sizes);
    });
    try {
      (void)SegmentationModel::load(f, "cpu");
      ADD_FAILURE() << "a three-class " << to_string(a) << " was loaded";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(f.string()), std::string::npos) << m;
      EXPECT_NE(m.find("head"), std::string::npos) << m;
    }
  }
}

TEST_F(ForeignModelFiles, AnotherInputChannelCountIsAnInputError) {
  // An input stem of another width (e.g. a 4-channel RGBN network): the first convolution's shape.
  const fs::path f = edited_model(Architecture::unet, "rgbn", [](const std::string&, const torch::Tensor& t) {
    if (t.dim() != 4 || t.size(1) != 3) return t;
    std::vector<int64_t> sizes = t.sizes().vec();
    sizes[1] = 4;
    return torch::zeros(sizes);
  });
  EXPECT_THROW(SegmentationModel::load(f, "cpu"), InputError);
}

}  // namespace
