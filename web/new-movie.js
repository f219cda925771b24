// The New movie page's document: a blank Flash 8 document (fla_equivalents/new_movie.toml) whose
// library holds the chapter's symbols by their linkage names, and the stages the reader may choose
// for it, each the instances one of the examples puts on stage (its fla_equivalents/<name>.toml),
// so a listing that names seg0, seg1 or ball finds them where the book's file had them.

export const NEW_MOVIE = Object.freeze({ name: "new_movie", title: "New movie", library: ["segment", "ball"] });

export const STAGE_CHOICES = [
  { id: "empty", from: null, label: "nothing on stage (attach from the library: segment, ball)" },
  { id: "one-segment", from: "ch14_01", label: "seg0 at 100%, in the middle (as ch14_01, ch14_02)" },
  { id: "two-dragged", from: "ch14_03", label: "seg0, seg1 at 50% (as ch14_03)" },
  { id: "six-dragged", from: "ch14_04", label: "seg0 … seg5 at 50% (as ch14_04)" },
  { id: "two-reaching", from: "ch14_07", label: "seg0 on seg1 at 50%, seg1 the base (as ch14_06, ch14_07, ch14_09)" },
  { id: "arm-and-ball", from: "ch14_08", label: "seg0 on seg1 at 50% and ball (as ch14_08)" },
];

export function findStageChoice(id) {
  return STAGE_CHOICES.find((choice) => choice.id === id) ?? null;
}

// The stage file of a choice: the blank document's text, then the [[instance]] tables of the
// example it names (an array of tables may go on at the end of a TOML file).
export function stageFileOf(blankText, exampleText) {
  if (exampleText === null) return blankText;
  const lines = exampleText.replace(/\r\n?/g, "\n").split("\n");
  const instances = [];
  let inInstance = false;
  for (const line of lines) {
    if (/^\s*\[/.test(line)) inInstance = /^\s*\[\[instance\]\]\s*(#.*)?$/.test(line);
    if (inInstance) instances.push(line);
  }
  return `${blankText.replace(/\n*$/, "\n")}\n${instances.join("\n").replace(/\n*$/, "\n")}`;
}
