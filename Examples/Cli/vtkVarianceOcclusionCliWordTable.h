// SPDX-FileCopyrightText: Copyright (c) 2026 the VarianceOcclusion authors
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVarianceOcclusionCliWordTable
 * @brief   The words an option takes and the enum values they stand for.
 *
 * A table of {word, value}: Find looks a word up, GetWord a value, and
 * ListWords says what the option expects ("none, hard or soft") when a word
 * is not in the table. An alias is found but never written or listed: a
 * value's word is its first entry that is not an alias.
 *
 * @sa
 * vtkVarianceOcclusionCliWords vtkVarianceOcclusionCliArguments
 */
#ifndef vtkVarianceOcclusionCliWordTable_h
#define vtkVarianceOcclusionCliWordTable_h

#include <initializer_list>
#include <string>
#include <vector>

class vtkVarianceOcclusionCliWordTable
{
public:
  struct Entry
  {
    std::string Word;
    int Value;
    bool Alias = false; // found, not listed
  };

  vtkVarianceOcclusionCliWordTable(std::initializer_list<Entry> entries);

  /**
   * The words of an enum named by the library (e.g.
   * vtkVarianceOcclusionParameters::EstimatorToString): value v of
   * [0, count) is written as its name in lower case with hyphens between
   * the words ("FourMomentUpper": four-moment-upper), then the aliases.
   */
  static vtkVarianceOcclusionCliWordTable FromNames(
    const char* (*name)(int), int count, std::initializer_list<Entry> aliases = {});

  /// The value of word, exactly as spelled; false when the table lacks it.
  bool Find(const std::string& word, int& value) const;

  /// The word of value, or nullptr when no word stands for it.
  const char* GetWord(int value) const;

  /// "a, b or c", aliases left out; with alsoAccepted, "a, b or alsoAccepted".
  std::string ListWords(const char* alsoAccepted = nullptr) const;

private:
  vtkVarianceOcclusionCliWordTable() = default;
  std::vector<Entry> Entries;
};

#endif
