#include "vtkVarianceOcclusionCliWordTable.h"

//------------------------------------------------------------------------------
vtkVarianceOcclusionCliWordTable::vtkVarianceOcclusionCliWordTable(
  std::initializer_list<Entry> entries)
  : Entries(entries)
{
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
      return entry.Word;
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
