#include "autograsp/task/task_tree.h"

#include <tinyxml2.h>

#include <fstream>
#include <set>
#include <sstream>

namespace autograsp::task {
namespace {

std::string Where(const std::string& source, int line) {
  return source + ":" + std::to_string(line) + ": ";
}

Result<TaskNode> ParseNode(const tinyxml2::XMLElement* e, const std::string& source, int depth) {
  if (depth > 64) return InvalidInput(Where(source, e->GetLineNum()) + "tree nested deeper than 64");
  TaskNode node;
  node.tag = e->Name();
  node.line = e->GetLineNum();
  if (node.tag == "BehaviorTree" || node.tag == "root") {
    return InvalidInput(Where(source, node.line) + "<" + node.tag + "> is not allowed inside a tree");
  }
  node.kind = KindOfTag(node.tag);
  node.name = node.tag;
  for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
    if (std::string(a->Name()) == "name") {
      node.name = a->Value();
    } else {
      node.attributes[a->Name()] = a->Value();
    }
  }
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (node.kind == TaskNode::Kind::kAction) {
      return InvalidInput(Where(source, c->GetLineNum()) + "action <" + node.tag +
                          "> cannot have children (only control nodes and decorators can)");
    }
    if (node.kind == TaskNode::Kind::kSubTree) {
      return InvalidInput(Where(source, c->GetLineNum()) +
                          "<SubTree> cannot have children; it names a <BehaviorTree> by ID");
    }
    Result<TaskNode> child = ParseNode(c, source, depth + 1);
    if (!child.ok()) return child.status();
    node.children.push_back(std::move(child).value());
  }
  if (node.kind == TaskNode::Kind::kControl && node.children.empty()) {
    return InvalidInput(Where(source, node.line) + "<" + node.tag + "> has no children");
  }
  if (node.kind == TaskNode::Kind::kDecorator && node.children.size() != 1) {
    return InvalidInput(Where(source, node.line) + "<" + node.tag +
                        "> needs exactly one child, has " + std::to_string(node.children.size()));
  }
  if (node.kind == TaskNode::Kind::kSubTree && !node.attributes.count("ID")) {
    return InvalidInput(Where(source, node.line) + "<SubTree> needs an ID attribute");
  }
  return node;
}

}  // namespace

TaskNode::Kind KindOfTag(const std::string& tag) {
  static const std::set<std::string> kControls = {"Sequence",         "SequenceWithMemory",
                                                  "ReactiveSequence", "Fallback",
                                                  "ReactiveFallback", "Parallel"};
  static const std::set<std::string> kDecorators = {
      "Inverter", "ForceSuccess", "ForceFailure", "Repeat", "RetryUntilSuccessful", "Timeout"};
  if (kControls.count(tag)) return TaskNode::Kind::kControl;
  if (kDecorators.count(tag)) return TaskNode::Kind::kDecorator;
  if (tag == "SubTree") return TaskNode::Kind::kSubTree;
  return TaskNode::Kind::kAction;
}

Result<TaskTree> ParseTaskString(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    return InvalidInput(Where(source, doc.ErrorLineNum()) + "XML parse error: " + doc.ErrorStr());
  }
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "root") {
    return InvalidInput(Where(source, root ? root->GetLineNum() : 1) +
                        "the top element must be <root BTCPP_format=\"4\">");
  }
  const char* format = root->Attribute("BTCPP_format");
  if (!format || std::string(format) != "4") {
    return InvalidInput(Where(source, root->GetLineNum()) +
                        "<root> needs BTCPP_format=\"4\" (the dialect of BehaviorTree.CPP v4)");
  }
  const char* main_id = root->Attribute("main_tree_to_execute");
  std::vector<const tinyxml2::XMLElement*> trees;
  for (const tinyxml2::XMLElement* t = root->FirstChildElement(); t; t = t->NextSiblingElement()) {
    if (std::string(t->Name()) != "BehaviorTree") {
      return InvalidInput(Where(source, t->GetLineNum()) + "unexpected <" + t->Name() +
                          "> under <root>; expected <BehaviorTree ID=...>");
    }
    if (!t->Attribute("ID")) {
      return InvalidInput(Where(source, t->GetLineNum()) + "<BehaviorTree> needs an ID attribute");
    }
    trees.push_back(t);
  }
  if (trees.empty()) return InvalidInput(Where(source, root->GetLineNum()) + "no <BehaviorTree>");
  const tinyxml2::XMLElement* chosen = nullptr;
  if (main_id) {
    for (auto* t : trees) {
      if (std::string(t->Attribute("ID")) == main_id) chosen = t;
    }
    if (!chosen) {
      return InvalidInput(Where(source, root->GetLineNum()) + "main_tree_to_execute=\"" + main_id +
                          "\" names no <BehaviorTree>");
    }
  } else if (trees.size() == 1) {
    chosen = trees[0];
  } else {
    return InvalidInput(Where(source, root->GetLineNum()) +
                        "several trees and no main_tree_to_execute attribute");
  }
  TaskTree tree;
  tree.source = source;
  tree.tree_id = chosen->Attribute("ID");
  for (const tinyxml2::XMLElement* t : trees) {
    const std::string id = t->Attribute("ID");
    if (tree.trees.count(id)) {
      return InvalidInput(Where(source, t->GetLineNum()) + "a second <BehaviorTree ID=\"" + id +
                          "\">");
    }
    const tinyxml2::XMLElement* top = t->FirstChildElement();
    if (!top) return InvalidInput(Where(source, t->GetLineNum()) + "<BehaviorTree> is empty");
    if (top->NextSiblingElement()) {
      return InvalidInput(Where(source, top->NextSiblingElement()->GetLineNum()) +
                          "a <BehaviorTree> has exactly one root node; wrap them in <Sequence>");
    }
    Result<TaskNode> node = ParseNode(top, source, 0);
    if (!node.ok()) return node.status();
    tree.trees[id] = std::move(node).value();
  }
  tree.root = tree.trees.at(tree.tree_id);
  return tree;
}

Result<TaskTree> ParseTaskFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return InvalidInput(path + ": cannot open task file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseTaskString(ss.str(), path);
}

}  // namespace autograsp::task
