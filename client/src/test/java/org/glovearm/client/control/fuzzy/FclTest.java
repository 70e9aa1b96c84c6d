// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.OptionalDouble;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class FclTest {
    /** A small valid file; the broken variants below each change one thing in it. */
    static final String SMALL = String.join("\n",
            "FUNCTION_BLOCK small",
            "VAR_INPUT",
            "  x : REAL;",
            "END_VAR",
            "VAR_OUTPUT",
            "  y : REAL;",
            "END_VAR",
            "FUZZIFY x",
            "  RANGE := (0 .. 10);",
            "  TERM low := (0, 1) (10, 0);",
            "  TERM high := trape 0 10 10 10;",
            "END_FUZZIFY",
            "DEFUZZIFY y",
            "  TERM small := trian -50 0 50;",
            "  TERM big := trian 50 100 150;",
            "  METHOD : COG;",
            "  RANGE := (-50 .. 150);",
            "END_DEFUZZIFY",
            "RULEBLOCK r",
            "  AND : MIN;",
            "  ACT : MIN;",
            "  ACCU : MAX;",
            "  RULE 1 : IF x IS low THEN y IS small;",
            "  RULE 2 : IF x IS high THEN y IS big;",
            "END_RULEBLOCK",
            "END_FUNCTION_BLOCK",
            "");

    @Test
    void smallFileParsesAndEvaluates() throws FclException {
        FuzzySystem system = Fcl.parse("small.fcl", SMALL);
        assertEquals("small", system.name());
        assertEquals(List.of("low", "high"), system.inputs().get(0).termNames());
        assertEquals(0, system.evaluate(0).get(0).getAsDouble(), 1e-9);
        assertEquals(100, system.evaluate(10).get(0).getAsDouble(), 1e-9);
        assertEquals(50, system.evaluate(5).get(0).getAsDouble(), 1e-9);
        // Clamped: far beyond the universe still fires the end rule.
        assertEquals(100, system.evaluate(1e9).get(0).getAsDouble(), 1e-9);
        assertEquals(0, system.evaluate(-1e9).get(0).getAsDouble(), 1e-9);
    }

    @Test
    void defaultFileShipsAndReachesBothEnds() {
        FuzzySystem system = Fcl.loadDefault();
        assertEquals(List.of("dxNorm", "dyNorm"), List.of(system.inputs().get(0).name(), system.inputs().get(1).name()));
        List<OptionalDouble> centre = system.evaluate(0, 0);
        assertEquals(90, centre.get(0).getAsDouble(), 1e-9);
        assertEquals(90, centre.get(1).getAsDouble(), 1e-9);
        List<OptionalDouble> corner = system.evaluate(0.5, -0.5);
        assertEquals(180, corner.get(0).getAsDouble(), 1e-9);
        assertEquals(180, corner.get(1).getAsDouble(), 1e-9);
        List<OptionalDouble> other = system.evaluate(-0.7, 0.7);
        assertEquals(0, other.get(0).getAsDouble(), 1e-9);
        assertEquals(0, other.get(1).getAsDouble(), 1e-9);
    }

    @Test
    void dangerousValuesAreRefusedNotGuessed() {
        FuzzySystem system = Fcl.loadDefault();
        assertThrows(IllegalArgumentException.class, () -> system.evaluate(Double.NaN, 0));
        assertThrows(IllegalArgumentException.class, () -> system.evaluate(0));
    }

    @Test
    void userFileReplacesTheDefaultByPath(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("mine.fcl");
        Files.writeString(file, SMALL);
        assertEquals("small", Fcl.load(file).name());
    }

    @Test
    void missingFileIsAnIoError(@TempDir Path dir) {
        assertThrows(IOException.class, () -> Fcl.load(dir.resolve("absent.fcl")));
    }

    @Test
    void binaryFileIsRefusedAsNotText(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("binary.fcl");
        Files.write(file, new byte[] {(byte) 0xff, (byte) 0xfe, 0, 1, 2});
        FclException e = assertThrows(FclException.class, () -> Fcl.load(file));
        assertTrue(e.getMessage().contains("not UTF-8"), e.getMessage());
    }

    @Test
    void hugeFileIsRefusedBeforeParsing(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("huge.fcl");
        Files.write(file, new byte[Fcl.MAX_FILE_CHARS + 1]);
        FclException e = assertThrows(FclException.class, () -> Fcl.load(file));
        assertTrue(e.getMessage().contains("larger than"), e.getMessage());
    }

    @Test
    void deepNestingIsRefusedWithoutOverflowingTheStack() {
        String deep = "(".repeat(100_000) + "x IS low" + ")".repeat(100_000);
        String text = SMALL.replace("IF x IS low THEN", "IF " + deep + " THEN");
        FclException e = assertThrows(FclException.class, () -> Fcl.parse("deep.fcl", text));
        assertEquals(23, e.line());
        assertTrue(e.getMessage().contains("nested deeper"), e.getMessage());
    }

    @Test
    void everyTruncationFailsCleanly() {
        // Cut the file at every token boundary: each prefix must fail with a located message, never an
        // unchecked exception.
        for (int cut = 0; cut < SMALL.length() - 1; cut++) {
            String prefix = SMALL.substring(0, cut);
            FclException e = assertThrows(FclException.class, () -> Fcl.parse("cut.fcl", prefix), "cut at " + cut);
            assertTrue(e.getMessage().startsWith("cut.fcl:"), e.getMessage());
        }
    }

    @Test
    void randomlyCorruptedFilesEitherParseOrFailWithALocatedError() {
        // Bounded fuzzing: 1000 variants of the shipped file with a few bytes replaced, inserted or
        // deleted. Nothing may escape but FclException (no runtime exception, no hang).
        String base = FuzzyOracleTest.readQuietly("/org/glovearm/client/control/default.fcl");
        java.util.Random random = new java.util.Random(2024);
        String alphabet = "()*:;=.,-+0123456789eE ISANDORNOTHENFUZIYRULE_\n\t\u0000\u00e9\u2028";
        int parsed = 0;
        for (int trial = 0; trial < 1000; trial++) {
            StringBuilder text = new StringBuilder(base);
            for (int edit = 1 + random.nextInt(3); edit > 0; edit--) {
                int at = random.nextInt(text.length());
                char c = alphabet.charAt(random.nextInt(alphabet.length()));
                switch (random.nextInt(3)) {
                    case 0 -> text.setCharAt(at, c);
                    case 1 -> text.insert(at, c);
                    default -> text.deleteCharAt(at);
                }
            }
            try {
                Fcl.parse("fuzz.fcl", text.toString());
                parsed++;
            } catch (FclException e) {
                assertTrue(e.getMessage().startsWith("fuzz.fcl:"), e.getMessage());
            }
        }
        // Some edits land in comments or spaces and leave a valid file: both paths were exercised.
        assertTrue(parsed > 0 && parsed < 1000, "parsed " + parsed);
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "unknown term         | IF x IS low THEN  | IF x IS medium THEN | 23 | 20 | has no term 'medium'",
        "unknown variable     | IF x IS low THEN  | IF z IS low THEN    | 23 | 15 | 'z' is not an input",
        "output in condition  | IF x IS low THEN  | IF y IS small THEN  | 23 | 15 | 'y' is not an input",
        "input in consequent  | THEN y IS small   | THEN x IS low       | 23 | 29 | 'x' is not an output",
        "missing semicolon    | y IS small;       | y IS small          | 24 | 3  | expected ';', found 'RULE'",
        "product operator     | AND : MIN         | AND : PROD          | 20 | 9  | AND : PROD is not supported",
        "bounded sum          | ACCU : MAX        | ACCU : BSUM         | 22 | 10 | ACCU : BSUM is not supported",
        "other defuzzifier    | METHOD : COG      | METHOD : MOM        | 16 | 12 | only METHOD : COG",
        "default value        | METHOD : COG;     | DEFAULT := 0;       | 16 | 3  | DEFAULT is not supported",
        "empty range          | RANGE := (0 .. 10) | RANGE := (10 .. 0) | 9  | 13 | RANGE needs min < max",
        "triangle order       | trian -50 0 50    | trian 50 0 -50      | 14 | 17 | parameters must not decrease",
        "degree above one     | (0, 1) (10, 0)    | (0, 2) (10, 0)      | 10 | 15 | outside 0..1",
        "duplicate term       | TERM high :=      | TERM low :=         | 11 | 8  | defined twice",
        "not real             | x : REAL          | x : INT             | 3  | 7  | must be REAL",
        "stray character      | RULE 2 :          | RULE 2 # :          | 24 | 10 | unexpected character '#'",
        "control character    | RULE 2 :          | RULE 2 \u0007 :     | 24 | 10 | unexpected character U+0007",
        "non-ASCII name       | TERM high         | TERM hígh           | 11 | 9  | unexpected character U+00ED",
        "open comment         | RULE 2 :          | (* RULE 2 :         | 24 | 3  | never closed",
        "huge number          | trian 50 100 150  | trian 50 100 1e999  | 15 | 28 | out of range",
        "long name            | FUNCTION_BLOCK small | FUNCTION_BLOCK aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa | 1 | 16 | longer than 64",
        "undeclared fuzzify   | FUZZIFY x         | FUZZIFY w           | 8  | 9  | 'w' is not declared",
        "junk after the end   | END_FUNCTION_BLOCK | END_FUNCTION_BLOCK x | 26 | 20 | expected the end of the file",
        "x far outside range  | trian -50 0 50    | trian -1e308 0 1e308 | 14 | 23 | x -1e308 lies outside the RANGE of 'y' (-50.0 .. 150.0)",
        "x just above range   | trian 50 100 150  | trian 50 100 150.5  | 15 | 28 | x 150.5 lies outside the RANGE of 'y'",
        "point x below range  | (0, 1) (10, 0)    | (-1, 1) (10, 0)     | 10 | 16 | x -1 lies outside the RANGE of 'x'",
        "output term unused   | THEN y IS big     | THEN y IS small     | 15 | 8  | no RULE names the term 'big' of 'y'",
        "input term unused    | IF x IS high      | IF x IS NOT low     | 11 | 8  | no RULE names the term 'high' of 'x'",
    })
    void malformedFilesNameLineAndColumn(String what, String from, String to, int line, int column, String message) {
        assertTrue(SMALL.contains(from), "test setup: " + from);
        String text = SMALL.replaceFirst(java.util.regex.Pattern.quote(from), java.util.regex.Matcher.quoteReplacement(to));
        FclException e = assertThrows(FclException.class, () -> Fcl.parse("bad.fcl", text));
        assertTrue(e.getMessage().contains(message), what + ": " + e.getMessage());
        assertEquals(line, e.line(), what + ": " + e.getMessage());
        assertEquals(column, e.column(), what + ": " + e.getMessage());
    }

    @Test
    void missingBlocksAreNamed() {
        FclException noRange = assertThrows(FclException.class,
                () -> Fcl.parse("bad.fcl", SMALL.replace("  RANGE := (0 .. 10);\n", "")));
        assertTrue(noRange.getMessage().contains("needs RANGE"), noRange.getMessage());
        FclException noDefuzzify = assertThrows(FclException.class, () -> Fcl.parse("bad.fcl",
                SMALL.replace("  y : REAL;", "  y : REAL;\n  q : REAL;")));
        assertTrue(noDefuzzify.getMessage().contains("'q' is declared but has no DEFUZZIFY"), noDefuzzify.getMessage());
        FclException noRules = assertThrows(FclException.class, () -> Fcl.parse("bad.fcl",
                SMALL.replace("  RULE 1 : IF x IS low THEN y IS small;\n  RULE 2 : IF x IS high THEN y IS big;\n", "")));
        assertTrue(noRules.getMessage().contains("no RULE"), noRules.getMessage());
    }

    @Test
    void aTermMayTouchTheEndsOfItsRange() throws FclException {
        // The refusal above is for x beyond the RANGE, not at it: SMALL's own sets end exactly on it.
        FuzzySystem system = Fcl.parse("edge.fcl", SMALL.replace("trian 50 100 150", "trian 50 150 150"));
        assertEquals(150, system.outputs().get(0).term(1).x(2), 0);
    }

    @Test
    void anOutputThatNoRuleSetsIsRefusedWhereItIsDefined() {
        // Every rule for 'base' deleted: the file used to run with the base frozen at 90 degrees.
        String shipped = FuzzyOracleTest.readQuietly("/org/glovearm/client/control/default.fcl");
        String noBaseRules = shipped.replaceAll("(?m)^ *RULE [1-5] :.*\\n", "");
        assertTrue(noBaseRules.length() < shipped.length(), "test setup: the base's rules were deleted");
        FclException e = assertThrows(FclException.class, () -> Fcl.parse("nobase.fcl", noBaseRules));
        assertEquals("no RULE sets the output 'base'", e.getMessage().substring(e.getMessage().indexOf(": ") + 2));
        int line = lineOf(shipped, "DEFUZZIFY base");
        assertEquals(line, e.line(), e.getMessage());
        assertEquals("DEFUZZIFY ".length() + 1, e.column(), e.getMessage());
    }

    @Test
    void aSecondOutputWithoutRulesIsNamed() {
        String text = SMALL.replace("  y : REAL;", "  y : REAL;\n  q : REAL;")
                .replace("END_DEFUZZIFY", "END_DEFUZZIFY\nDEFUZZIFY q\n  RANGE := (0 .. 1);\n  TERM t := trian 0 0.5 1;\n"
                        + "  METHOD : COG;\nEND_DEFUZZIFY");
        FclException e = assertThrows(FclException.class, () -> Fcl.parse("q.fcl", text));
        assertTrue(e.getMessage().startsWith("q.fcl:20:11: no RULE sets the output 'q'"), e.getMessage());
    }

    private static int lineOf(String text, String start) {
        String[] lines = text.split("\n", -1);
        for (int i = 0; i < lines.length; i++) {
            if (lines[i].startsWith(start)) {
                return i + 1;
            }
        }
        throw new AssertionError("no line starts with " + start);
    }

    @Test
    void commentsAndCaseOfKeywordsDoNotMatter() throws FclException {
        String text = "// leading comment\n" + SMALL.replace("FUZZIFY x", "fuzzify x (* inline *)")
                .replace("RULE 1 : IF", "rule 1 : if").replace("THEN y IS big", "then y is big")
                .replace("END_FUZZIFY", "end_fuzzify // trailing comment");
        assertTrue(!text.equals(SMALL) && text.contains("then y is big"), "test setup");
        FuzzySystem original = Fcl.parse("small.fcl", SMALL);
        FuzzySystem relaxed = Fcl.parse("c.fcl", text);
        assertEquals(original.rules().size(), relaxed.rules().size());
        // The same sets and rules, so the same output everywhere across the input's range.
        for (double x = -1; x <= 11; x += 0.25) {
            assertEquals(original.evaluate(x).get(0).getAsDouble(), relaxed.evaluate(x).get(0).getAsDouble(), 0, "x=" + x);
        }
    }
}
