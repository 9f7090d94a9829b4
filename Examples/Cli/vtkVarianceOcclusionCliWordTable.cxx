// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
#include "vtkVarianceOcclusionCliWordTable.h"

#include <cctype>

//------------------------------------------------------------------------------
vtkVarianceOcclusionCliWordTable::vtkVarianceOcclusionCliWordTable(
  std::initializer_list<Entry> entries)
  : Entries(entries)
{
}

//------------------------------------------------------------------------------
vtkVarianceOcclusionCliWordTable vtkVarianceOcclusionCliWordTable::FromNames(
  const char* (*name)(int), int count, std::initializer_list<Entry> aliases)
{
  vtkVarianceOcclusionCliWordTable table;
  for (int value = 0; value < count; ++value)
  {
    std::string word;
    for (const char* c = name(value); *c; ++c)
    {
      const unsigned char letter = static_cast<unsigned char>(*c);
      if (std::isupper(letter) && !word.empty())
      {
        word += '-';
      }
      word += static_cast<char>(std::tolower(letter));
    }
    table.Entries.push_back({ word, value, false });
  }
  table.Entries.insert(table.Entries.end(), aliases.begin(), aliases.end());
  return table;
}

//------------------------------------------------------------------------------
bool vtkVarianceOcclusionCliWordTable::Find(const std::string& word, int& value) const
{
  for (const Entry& entry : this->Entries)
  {
    if (word == entry.Word)
    {
      value = entry.Value;
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
const char* vtkVarianceOcclusionCliWordTable::GetWord(int value) const
{
  for (const Entry& entry : this->Entries)
  {
    if (!entry.Alias && entry.Value == value)
    {
      return entry.Word.c_str();
    }
  }
  return nullptr;
}

//------------------------------------------------------------------------------
std::string vtkVarianceOcclusionCliWordTable::ListWords(const char* alsoAccepted) const
{
  std::vector<std::string> words;
  for (const Entry& entry : this->Entries)
  {
    if (!entry.Alias)
    {
      words.emplace_back(entry.Word);
    }
  }
  if (alsoAccepted)
  {
    words.emplace_back(alsoAccepted);
  }
  std::string list;
  for (size_t i = 0; i < words.size(); ++i)
  {
    list += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  }
  return list;
}
