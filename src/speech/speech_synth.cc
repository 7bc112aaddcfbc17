#include "speech/speech_synth.h"

#include <espeak-ng/espeak_ng.h>
#include <espeak-ng/speak_lib.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <stdexcept>

namespace mexi {

namespace {

// espeak-ng is one global synthesiser per process; it cannot be initialised again after
// espeak_ng_Terminate (it hangs), so it is initialised once and kept
std::mutex g_espeak_mutex;
std::optional<std::string> g_claimed_path;  // the data folder of the process's synthesiser
bool g_initialised = false;                 // espeak-ng initialised from it
int g_sample_rate_hz = 0;

std::string StatusMessage(espeak_ng_STATUS status) {
  char text[512] = {};
  espeak_ng_GetStatusCodeMessage(status, text, sizeof text);
  return text;
}

// the synth callback appends to the vector handed in as user_data; returning 0 continues
int CollectSamples(short* wav, int sample_count, espeak_EVENT* events) {
  if (wav == nullptr || sample_count <= 0 || events == nullptr) return 0;
  auto* out = static_cast<std::vector<int16_t>*>(events->user_data);
  if (out != nullptr) out->insert(out->end(), wav, wav + sample_count);
  return 0;
}

// what the synthesis child reports before its samples
enum ChildStatus : int32_t { kChildOk = 0, kChildNoVoice = 1, kChildSynthFailed = 2 };

bool WriteAll(int fd, const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// runs in the forked child: espeak's state there is the pristine state after initialisation
[[noreturn]] void SynthesizeInChild(int fd, const std::string& text, const VoiceSettings& voice) {
  std::vector<int16_t> pcm;
  int32_t status = kChildOk;
  if (espeak_SetVoiceByName(voice.language.c_str()) != EE_OK) {
    status = kChildNoVoice;
  } else {
    espeak_SetParameter(espeakRATE, voice.rate_wpm, 0);
    espeak_SetParameter(espeakPITCH, voice.pitch, 0);
    espeak_SetParameter(espeakRANGE, voice.range, 0);
    espeak_SetParameter(espeakVOLUME, voice.volume, 0);
    if (!text.empty()) {
      if (espeak_Synth(text.c_str(), text.size() + 1, 0, POS_CHARACTER, 0, espeakCHARS_UTF8, nullptr, &pcm) != EE_OK) {
        status = kChildSynthFailed;
      }
      espeak_Synchronize();
    }
  }
  const auto count = static_cast<uint64_t>(pcm.size());
  const bool ok = WriteAll(fd, &status, sizeof status) && WriteAll(fd, &count, sizeof count) &&
                  WriteAll(fd, pcm.data(), pcm.size() * sizeof(int16_t));
  _exit(ok ? 0 : 1);
}

// espeak-ng's sample rate without initialising it: the first 8 bytes of its phondata are the
// data's version and the rate the voices were built for (what espeak_ng_GetSampleRate will
// say); 0 when the data cannot be read
int ProbeSampleRateHz(const std::string& data_path) {
  espeak_ng_InitializePath(data_path.empty() ? nullptr : data_path.c_str());
  const char* home = nullptr;
  espeak_Info(&home);
  if (home == nullptr) return 0;
  std::ifstream in(std::filesystem::path(home) / "phondata", std::ios::binary);
  unsigned char header[8] = {};
  if (!in.read(reinterpret_cast<char*>(header), sizeof header)) return 0;
  return header[4] | header[5] << 8 | header[6] << 16 | header[7] << 24;
}

// initialises the one synthesiser (g_espeak_mutex held); @throws std::runtime_error
void InitializeEspeak(const std::string& data_path) {
  // the espeak_ng_* calls report errors as status codes; espeak_Initialize would exit(1)
  espeak_ng_InitializePath(data_path.empty() ? nullptr : data_path.c_str());
  espeak_ng_ERROR_CONTEXT context = nullptr;
  const espeak_ng_STATUS status = espeak_ng_Initialize(&context);
  if (status != ENS_OK) {
    espeak_ng_ClearErrorContext(&context);
    throw std::runtime_error("espeak-ng: cannot initialise from " +
                             (data_path.empty() ? std::string("the default data folder") : data_path) + " (" +
                             StatusMessage(status) + "); install espeak-ng-data (tools/setup.sh does)");
  }
  // synchronous: espeak_Synth returns when all samples went through the callback
  const espeak_ng_STATUS out = espeak_ng_InitializeOutput(ENOUTPUT_MODE_SYNCHRONOUS, 0, nullptr);
  if (out != ENS_OK)
    throw std::runtime_error("espeak-ng: cannot set up synchronous output (" + StatusMessage(out) + ")");
  espeak_SetSynthCallback(&CollectSamples);
  if (espeak_SetVoiceByName("en") != EE_OK) {
    throw std::runtime_error("espeak-ng: the default voice 'en' is missing from the espeak-ng data");
  }
  if (g_sample_rate_hz != 0 && espeak_ng_GetSampleRate() != g_sample_rate_hz) {
    throw std::runtime_error("espeak-ng: its data says " + std::to_string(g_sample_rate_hz) + " Hz, the synthesiser " +
                             std::to_string(espeak_ng_GetSampleRate()) + " Hz");
  }
  g_sample_rate_hz = espeak_ng_GetSampleRate();
  g_initialised = true;
}

}  // namespace

SpeechSynth::SpeechSynth(const std::string& data_path) : data_path_(data_path) {
  std::lock_guard lock(g_espeak_mutex);
  if (g_claimed_path) {
    if (*g_claimed_path != data_path) {
      throw std::runtime_error("espeak-ng: already initialised from '" + *g_claimed_path +
                               "' in this process; cannot switch to '" + data_path + "'");
    }
    sample_rate_hz_ = g_sample_rate_hz;
    return;
  }
  // espeak-ng silently falls back to its default folder for a bad path: check it here
  if (!data_path.empty() && !std::filesystem::exists(std::filesystem::path(data_path) / "phontab")) {
    throw std::runtime_error("espeak-ng: no voice data in " + data_path +
                             " (expected phontab there); install espeak-ng-data or fix data_path");
  }
  // espeak-ng is initialised at the first utterance (a run that never speaks goes without);
  // data it cannot read is initialised now, for its error
  g_sample_rate_hz = ProbeSampleRateHz(data_path);
  if (g_sample_rate_hz <= 0) {
    g_sample_rate_hz = 0;
    InitializeEspeak(data_path);
  }
  g_claimed_path = data_path;
  sample_rate_hz_ = g_sample_rate_hz;
}

SpeechSynth::~SpeechSynth() = default;

Utterance SpeechSynth::Synthesize(const std::string& text, const VoiceSettings& voice) {
  // espeak-ng carries wave-generator state (pitch phase, flutter) from one utterance to the
  // next, so the same text would sound slightly different each time; synthesising in a forked
  // child starts every utterance from the same state, which makes the samples deterministic
  std::lock_guard lock(g_espeak_mutex);
  if (!g_initialised) InitializeEspeak(data_path_);
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("speech: pipe failed: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    throw std::runtime_error(std::string("speech: fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    close(fds[0]);
    SynthesizeInChild(fds[1], text, voice);
  }
  close(fds[1]);
  std::vector<char> bytes;
  char buffer[65536];
  for (;;) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  close(fds[0]);
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
  }

  int32_t status = kChildSynthFailed;
  uint64_t count = 0;
  constexpr std::size_t kHeader = sizeof status + sizeof count;
  if (bytes.size() >= kHeader) {
    std::memcpy(&status, bytes.data(), sizeof status);
    std::memcpy(&count, bytes.data() + sizeof status, sizeof count);
  }
  if (status == kChildNoVoice)
    throw std::runtime_error("espeak-ng: no voice '" + voice.language + "' in the espeak-ng data");
  if (status != kChildOk || !WIFEXITED(wstatus) || WEXITSTATUS(wstatus) != 0 ||
      bytes.size() != kHeader + count * sizeof(int16_t)) {
    throw std::runtime_error("espeak-ng: synthesis failed for \"" + text + "\"");
  }
  Utterance u;
  u.sample_rate_hz = sample_rate_hz_;
  u.pcm.resize(count);
  // empty text is silence: no samples, and memcpy must not see a null destination
  if (count > 0) std::memcpy(u.pcm.data(), bytes.data() + kHeader, count * sizeof(int16_t));
  return u;
}

}  // namespace mexi
