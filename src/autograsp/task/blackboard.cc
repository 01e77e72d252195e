#include "autograsp/task/blackboard.h"

namespace autograsp::task {

std::shared_ptr<Blackboard> Blackboard::Create(std::shared_ptr<Blackboard> parent) {
  auto bb = std::shared_ptr<Blackboard>(new Blackboard);
  bb->parent_ = std::move(parent);
  return bb;
}

void Blackboard::AddRemapping(const std::string& internal_key, const std::string& parent_key) {
  remapping_[internal_key] = parent_key;
}

std::pair<Blackboard*, std::string> Blackboard::Resolve(const std::string& key) {
  Blackboard* bb = this;
  std::string k = key;
  while (true) {
    if (!k.empty() && k[0] == '@') {
      while (bb->parent_) bb = bb->parent_.get();
      return {bb, k.substr(1)};
    }
    if (!bb->parent_) return {bb, k};
    auto r = bb->remapping_.find(k);
    if (r != bb->remapping_.end()) {
      k = r->second;
      bb = bb->parent_.get();
      continue;
    }
    if (bb->entries_.count(k)) return {bb, k};
    if (bb->auto_remap_ && !k.empty() && k[0] != '_') {
      bb = bb->parent_.get();
      continue;
    }
    return {bb, k};
  }
}

const Blackboard::Entry* Blackboard::Find(const std::string& key) const {
  auto [owner, local] = const_cast<Blackboard*>(this)->Resolve(key);
  auto it = owner->entries_.find(local);
  return it == owner->entries_.end() ? nullptr : &it->second;
}

std::vector<std::string> Blackboard::LocalKeys() const {
  std::vector<std::string> keys;
  for (const auto& [k, e] : entries_) keys.push_back(k);
  return keys;
}

}  // namespace autograsp::task
