// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.glovearm.client.control.fuzzy.FclLexer.Kind;
import org.glovearm.client.control.fuzzy.FclLexer.Token;

/**
 * Reads the subset of IEC 61131-7 Fuzzy Control Language the controller needs (docs/fuzzy.md):
 * one FUNCTION_BLOCK with VAR_INPUT/VAR_OUTPUT of type REAL; FUZZIFY and DEFUZZIFY blocks with a
 * RANGE and TERMs given as points {@code (x, degree) ...}, {@code trian a b c} or
 * {@code trape a b c d}; DEFUZZIFY with METHOD : COG; RULEBLOCKs whose operators, when stated,
 * are AND : MIN, OR : MAX, ACT : MIN, ACCU : MAX; rules {@code RULE n : IF a IS [NOT] b AND/OR
 * (...) THEN c IS d, e IS f;}. Anything else is refused with the line and column, never ignored,
 * so a rule file means exactly what it says. So is a file that parses but cannot mean what it
 * seems to: a term's x outside its variable's RANGE (where {@code trian -1e308 0 1e308} would
 * overflow the centroid and turn a curve upside down), an output no rule sets (it would sit still
 * at its centre) and a term no rule names (a set that can never take part).
 */
public final class Fcl {
    /** The classpath resource of the file the client ships. */
    public static final String DEFAULT_RESOURCE = "/org/glovearm/client/control/default.fcl";
    public static final String WRIST_CLAW_RESOURCE = "/org/glovearm/client/control/wrist-claw.fcl";
    /** Larger files are refused before parsing: a rule file is a few kilobytes. */
    public static final int MAX_FILE_CHARS = 1 << 20;
    static final int MAX_TERMS = 64;
    static final int MAX_POINTS = 64;
    static final int MAX_RULES = 4096;
    static final int MAX_NESTING = 32;

    private final String source;
    private final List<Token> tokens;
    private int next;
    private final Map<String, Token> inputDecls = new LinkedHashMap<>();
    private final Map<String, Token> outputDecls = new LinkedHashMap<>();
    private final Map<String, LinguisticVariable> fuzzified = new LinkedHashMap<>();
    private final Map<String, LinguisticVariable> defuzzified = new LinkedHashMap<>();
    private final List<RuleText> ruleTexts = new ArrayList<>();
    /** Where each FUZZIFY/DEFUZZIFY block names its variable, and where each term is defined. */
    private final Map<String, Token> blockNames = new LinkedHashMap<>();
    /** The terms that rules name, by variable, filled as the rules are resolved. */
    private final Map<String, Set<String>> named = new HashMap<>();
    private final Map<String, Map<String, Token>> termNames = new LinkedHashMap<>();
    /** The x coordinates of the term being read, with where each was written. */
    private final List<XAt> termXs = new ArrayList<>();

    /** A rule as read, resolved against the variables once the whole block is known. */
    private record RuleText(String label, Token at, Condition condition, List<Token[]> consequents) {}

    /** Unresolved antecedent tree: leaf (variable, term, not) or (op, left, right). */
    private record Condition(Token variable, Token term, boolean negated, String op, Condition left, Condition right) {}

    /** One x coordinate of a term, kept to check against the RANGE, which may come after it. */
    private record XAt(Token at, double x) {}

    private Fcl(String source, List<Token> tokens) {
        this.source = source;
        this.tokens = tokens;
    }

    /** Parses FCL text; source names it in error messages (a file name). */
    public static FuzzySystem parse(String source, String text) throws FclException {
        if (text.length() > MAX_FILE_CHARS) {
            throw new FclException(source, 0, 0, "file is larger than " + MAX_FILE_CHARS + " characters");
        }
        return new Fcl(source, FclLexer.tokens(source, text)).functionBlock();
    }

    /** Reads a user's rule file (UTF-8), which replaces the shipped default. */
    public static FuzzySystem load(Path file) throws IOException, FclException {
        if (Files.size(file) > MAX_FILE_CHARS) {
            throw new FclException(file.toString(), 0, 0, "file is larger than " + MAX_FILE_CHARS + " bytes");
        }
        return parse(file.toString(), decode(file.toString(), Files.readAllBytes(file)));
    }

    /** The rule file shipped in the client's resources. */
    public static FuzzySystem loadDefault() {
        return loadShipped(DEFAULT_RESOURCE);
    }

    /** The wrist and claw rules shipped beside the default (issue 15, docs/fuzzy.md). */
    public static FuzzySystem loadWristClaw() {
        return loadShipped(WRIST_CLAW_RESOURCE);
    }

    private static FuzzySystem loadShipped(String resource) {
        String name = resource.substring(resource.lastIndexOf('/') + 1);
        try (InputStream in = Fcl.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IllegalStateException("resource " + resource + " is missing from the client jar");
            }
            return parse(name, decode(name, in.readAllBytes()));
        } catch (IOException | FclException e) {
            throw new IllegalStateException("the shipped rule file is unreadable: " + e.getMessage(), e);
        }
    }

    private static String decode(String source, byte[] bytes) throws FclException {
        try {
            return StandardCharsets.UTF_8.newDecoder()
                    .onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(java.nio.ByteBuffer.wrap(bytes)).toString();
        } catch (CharacterCodingException e) {
            throw new FclException(source, 0, 0, "file is not UTF-8 text");
        }
    }

    // ---- structure -------------------------------------------------------------------------

    private FuzzySystem functionBlock() throws FclException {
        expectWord("FUNCTION_BLOCK");
        String name = name("a function block name");
        while (!peek().is("END_FUNCTION_BLOCK")) {
            section();
        }
        next++;
        if (peek().kind() != Kind.END) {
            throw error(peek(), "expected the end of the file after END_FUNCTION_BLOCK, found " + peek().shown());
        }
        return build(name);
    }

    private void section() throws FclException {
        Token at = take();
        if (at.is("VAR_INPUT")) {
            declarations(inputDecls);
        } else if (at.is("VAR_OUTPUT")) {
            declarations(outputDecls);
        } else if (at.is("FUZZIFY")) {
            variableBlock(at, inputDecls, fuzzified, "END_FUZZIFY", false);
        } else if (at.is("DEFUZZIFY")) {
            variableBlock(at, outputDecls, defuzzified, "END_DEFUZZIFY", true);
        } else if (at.is("RULEBLOCK")) {
            ruleBlock();
        } else {
            throw error(at, "expected VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, RULEBLOCK or END_FUNCTION_BLOCK, found " + at.shown());
        }
    }

    private void declarations(Map<String, Token> into) throws FclException {
        while (!peek().is("END_VAR")) {
            Token nameToken = peek();
            String variable = name("a variable name or END_VAR");
            if (inputDecls.containsKey(variable) || outputDecls.containsKey(variable)) {
                throw error(nameToken, "variable '" + variable + "' is declared twice");
            }
            expectSymbol(":");
            Token type = take();
            if (!type.is("REAL")) {
                throw error(type, "variable '" + variable + "' must be REAL, found " + type.shown());
            }
            expectSymbol(";");
            into.put(variable, nameToken);
        }
        next++;
    }

    private void variableBlock(Token at, Map<String, Token> declared, Map<String, LinguisticVariable> into,
            String end, boolean isOutput) throws FclException {
        Token nameToken = peek();
        String variable = name("a variable name");
        if (!declared.containsKey(variable)) {
            throw error(nameToken, "'" + variable + "' is not declared in " + (isOutput ? "VAR_OUTPUT" : "VAR_INPUT"));
        }
        if (into.containsKey(variable)) {
            throw error(nameToken, at.text() + " " + variable + " appears twice");
        }
        Map<String, MembershipFunction> terms = new LinkedHashMap<>();
        List<XAt> xs = new ArrayList<>();
        blockNames.put(variable, nameToken);
        termNames.put(variable, new LinkedHashMap<>());
        double[] range = null;
        boolean method = false;
        while (!peek().is(end)) {
            Token item = take();
            if (item.is("TERM")) {
                term(variable, terms, xs);
            } else if (item.is("RANGE")) {
                if (range != null) {
                    throw error(item, "RANGE is given twice for '" + variable + "'");
                }
                range = range();
            } else if (isOutput && item.is("METHOD")) {
                method(item);
                method = true;
            } else if (isOutput && item.is("DEFAULT")) {
                throw error(item, "DEFAULT is not supported: when no rule fires the controller holds its last command");
            } else if (item.kind() == Kind.END) {
                throw error(item, "file ends inside " + at.text() + " " + variable + ": " + end + " is missing");
            } else {
                throw error(item, "expected TERM, RANGE" + (isOutput ? ", METHOD" : "") + " or " + end + ", found " + item.shown());
            }
        }
        Token endToken = take();
        if (terms.isEmpty()) {
            throw error(endToken, "'" + variable + "' has no TERM");
        }
        if (range == null) {
            throw error(endToken, "'" + variable + "' needs RANGE := (min .. max);");
        }
        if (isOutput && !method) {
            throw error(endToken, "'" + variable + "' needs METHOD : COG;");
        }
        for (XAt x : xs) {
            if (x.x() < range[0] || x.x() > range[1]) {
                throw error(x.at(), "x " + x.at().text() + " lies outside the RANGE of '" + variable + "' ("
                        + range[0] + " .. " + range[1] + ")");
            }
        }
        into.put(variable, new LinguisticVariable(variable, range[0], range[1], terms));
    }

    private void term(String variable, Map<String, MembershipFunction> terms, List<XAt> xs) throws FclException {
        Token nameToken = peek();
        String term = name("a term name");
        if (terms.containsKey(term)) {
            throw error(nameToken, "term '" + term + "' of '" + variable + "' is defined twice");
        }
        if (terms.size() >= MAX_TERMS) {
            throw error(nameToken, "'" + variable + "' has more than " + MAX_TERMS + " terms");
        }
        expectSymbol(":=");
        Token shapeAt = peek();
        MembershipFunction shape;
        termXs.clear();
        try {
            shape = shape();
        } catch (IllegalArgumentException e) {
            throw error(shapeAt, "term '" + term + "': " + e.getMessage());
        }
        expectSymbol(";");
        terms.put(term, shape);
        termNames.get(variable).put(term, nameToken);
        xs.addAll(termXs);
    }

    private MembershipFunction shape() throws FclException {
        Token at = peek();
        if (at.is("trian")) {
            next++;
            return MembershipFunction.triangle(x(), x(), x());
        }
        if (at.is("trape")) {
            next++;
            return MembershipFunction.trapezoid(x(), x(), x(), x());
        }
        if (at.is("(")) {
            return pointList();
        }
        throw error(at, "expected points '(x, degree) ...', 'trian a b c' or 'trape a b c d', found " + at.shown());
    }

    private MembershipFunction pointList() throws FclException {
        List<double[]> points = new ArrayList<>();
        while (peek().is("(")) {
            if (points.size() >= MAX_POINTS) {
                throw error(peek(), "a term has more than " + MAX_POINTS + " points");
            }
            next++;
            double x = x();
            expectSymbol(",");
            double degree = number();
            expectSymbol(")");
            points.add(new double[] {x, degree});
        }
        double[] xs = new double[points.size()];
        double[] degrees = new double[points.size()];
        for (int i = 0; i < xs.length; i++) {
            xs[i] = points.get(i)[0];
            degrees[i] = points.get(i)[1];
        }
        return MembershipFunction.points(xs, degrees);
    }

    private double[] range() throws FclException {
        expectSymbol(":=");
        expectSymbol("(");
        Token at = peek();
        double min = number();
        expectSymbol("..");
        double max = number();
        expectSymbol(")");
        expectSymbol(";");
        if (!(min < max)) {
            throw error(at, "RANGE needs min < max, found " + min + " .. " + max);
        }
        return new double[] {min, max};
    }

    private void method(Token at) throws FclException {
        expectSymbol(":");
        Token value = take();
        if (!value.is("COG")) {
            throw error(value, "only METHOD : COG (centre of gravity) is supported, found " + value.shown());
        }
        expectSymbol(";");
    }

    // ---- rules -----------------------------------------------------------------------------

    private void ruleBlock() throws FclException {
        name("a rule block name");
        while (!peek().is("END_RULEBLOCK")) {
            Token item = take();
            if (item.is("AND")) {
                operator(item, "MIN");
            } else if (item.is("OR")) {
                operator(item, "MAX");
            } else if (item.is("ACT")) {
                operator(item, "MIN");
            } else if (item.is("ACCU")) {
                operator(item, "MAX");
            } else if (item.is("RULE")) {
                rule(item);
            } else if (item.kind() == Kind.END) {
                throw error(item, "file ends inside RULEBLOCK: END_RULEBLOCK is missing");
            } else {
                throw error(item, "expected AND, OR, ACT, ACCU, RULE or END_RULEBLOCK, found " + item.shown());
            }
        }
        next++;
    }

    private void operator(Token at, String supported) throws FclException {
        expectSymbol(":");
        Token value = take();
        if (!value.is(supported)) {
            throw error(value, at.text() + " : " + value.text() + " is not supported; this engine implements "
                    + at.text() + " : " + supported);
        }
        expectSymbol(";");
    }

    private void rule(Token at) throws FclException {
        if (ruleTexts.size() >= MAX_RULES) {
            throw error(at, "more than " + MAX_RULES + " rules");
        }
        Token label = take();
        if (label.kind() != Kind.NUMBER && label.kind() != Kind.WORD) {
            throw error(label, "expected a rule label after RULE, found " + label.shown());
        }
        expectSymbol(":");
        expectWord("IF");
        Condition condition = orCondition(0);
        expectWord("THEN");
        List<Token[]> consequents = new ArrayList<>();
        do {
            Token variable = peek();
            name("an output variable");
            expectWord("IS");
            Token term = peek();
            name("an output term");
            consequents.add(new Token[] {variable, term});
        } while (acceptSymbol(","));
        expectSymbol(";");
        ruleTexts.add(new RuleText(label.text(), at, condition, consequents));
    }

    private Condition orCondition(int depth) throws FclException {
        Condition left = andCondition(depth);
        while (peek().is("OR")) {
            next++;
            left = new Condition(null, null, false, "OR", left, andCondition(depth));
        }
        return left;
    }

    private Condition andCondition(int depth) throws FclException {
        Condition left = primary(depth);
        while (peek().is("AND")) {
            next++;
            left = new Condition(null, null, false, "AND", left, primary(depth));
        }
        return left;
    }

    private Condition primary(int depth) throws FclException {
        if (peek().is("(")) {
            if (depth >= MAX_NESTING) {
                throw error(peek(), "parentheses nested deeper than " + MAX_NESTING);
            }
            next++;
            Condition inner = orCondition(depth + 1);
            expectSymbol(")");
            return inner;
        }
        Token variable = peek();
        name("an input variable or '('");
        expectWord("IS");
        boolean negated = false;
        if (peek().is("NOT")) {
            next++;
            negated = true;
        }
        Token term = peek();
        name("an input term");
        return new Condition(variable, term, negated, null, null, null);
    }

    // ---- resolution ------------------------------------------------------------------------

    private FuzzySystem build(String name) throws FclException {
        List<LinguisticVariable> inputs = variables(inputDecls, fuzzified, "FUZZIFY");
        List<LinguisticVariable> outputs = variables(outputDecls, defuzzified, "DEFUZZIFY");
        if (ruleTexts.isEmpty()) {
            throw new FclException(source, 0, 0, "the function block has no RULE");
        }
        List<Rule> rules = new ArrayList<>();
        for (RuleText text : ruleTexts) {
            rules.add(resolve(text, inputs, outputs));
        }
        for (LinguisticVariable output : outputs) {
            if (!named.containsKey(output.name())) {
                throw error(blockNames.get(output.name()), "no RULE sets the output '" + output.name() + "'");
            }
        }
        for (Map.Entry<String, Map<String, Token>> variable : termNames.entrySet()) {
            for (Map.Entry<String, Token> term : variable.getValue().entrySet()) {
                if (!named.getOrDefault(variable.getKey(), Set.of()).contains(term.getKey())) {
                    throw error(term.getValue(), "no RULE names the term '" + term.getKey() + "' of '"
                            + variable.getKey() + "'");
                }
            }
        }
        return new FuzzySystem(name, inputs, outputs, rules);
    }

    private List<LinguisticVariable> variables(Map<String, Token> declared, Map<String, LinguisticVariable> defined,
            String block) throws FclException {
        if (declared.isEmpty()) {
            throw new FclException(source, 0, 0, "no " + (block.equals("FUZZIFY") ? "VAR_INPUT" : "VAR_OUTPUT") + " variable is declared");
        }
        List<LinguisticVariable> variables = new ArrayList<>();
        for (Map.Entry<String, Token> entry : declared.entrySet()) {
            LinguisticVariable variable = defined.get(entry.getKey());
            if (variable == null) {
                throw error(entry.getValue(), "'" + entry.getKey() + "' is declared but has no " + block + " block");
            }
            variables.add(variable);
        }
        return variables;
    }

    private Rule resolve(RuleText text, List<LinguisticVariable> inputs, List<LinguisticVariable> outputs) throws FclException {
        Antecedent antecedent = resolve(text.condition(), inputs);
        int[] outs = new int[text.consequents().size()];
        int[] terms = new int[outs.length];
        for (int k = 0; k < outs.length; k++) {
            Token[] pair = text.consequents().get(k);
            outs[k] = variableIndex(outputs, pair[0], "output");
            terms[k] = termIndex(outputs.get(outs[k]), pair[1]);
        }
        return new Rule(text.label(), antecedent, outs, terms);
    }

    private Antecedent resolve(Condition condition, List<LinguisticVariable> inputs) throws FclException {
        if (condition.op() == null) {
            int input = variableIndex(inputs, condition.variable(), "input");
            return new Antecedent.Is(input, termIndex(inputs.get(input), condition.term()), condition.negated());
        }
        Antecedent left = resolve(condition.left(), inputs);
        Antecedent right = resolve(condition.right(), inputs);
        return condition.op().equals("AND") ? new Antecedent.And(left, right) : new Antecedent.Or(left, right);
    }

    private int variableIndex(List<LinguisticVariable> variables, Token at, String role) throws FclException {
        for (int i = 0; i < variables.size(); i++) {
            if (variables.get(i).name().equals(at.text())) {
                return i;
            }
        }
        throw error(at, "'" + at.text() + "' is not an " + role + " variable");
    }

    private int termIndex(LinguisticVariable variable, Token at) throws FclException {
        int index = variable.termIndex(at.text());
        if (index < 0) {
            throw error(at, "'" + variable.name() + "' has no term '" + at.text() + "' (terms: "
                    + String.join(", ", variable.termNames()) + ")");
        }
        named.computeIfAbsent(variable.name(), v -> new HashSet<>()).add(at.text());
        return index;
    }

    // ---- tokens ----------------------------------------------------------------------------

    private Token peek() {
        return tokens.get(next);
    }

    private Token take() {
        Token token = tokens.get(next);
        if (token.kind() != Kind.END) {
            next++;
        }
        return token;
    }

    private String name(String what) throws FclException {
        Token token = take();
        if (token.kind() != Kind.WORD) {
            throw error(token, "expected " + what + ", found " + token.shown());
        }
        return token.text();
    }

    private double number() throws FclException {
        Token token = take();
        if (token.kind() != Kind.NUMBER) {
            throw error(token, "expected a number, found " + token.shown());
        }
        double value = Double.parseDouble(token.text());
        if (!Double.isFinite(value)) {
            throw error(token, "number " + token.text() + " is out of range");
        }
        return value;
    }

    /** A number that is an x coordinate of the term being read. */
    private double x() throws FclException {
        Token at = peek();
        double x = number();
        termXs.add(new XAt(at, x));
        return x;
    }

    private void expectWord(String word) throws FclException {
        Token token = take();
        if (token.kind() != Kind.WORD || !token.is(word)) {
            throw error(token, "expected " + word + ", found " + token.shown());
        }
    }

    private void expectSymbol(String symbol) throws FclException {
        Token token = take();
        if (token.kind() != Kind.SYMBOL || !token.text().equals(symbol)) {
            throw error(token, "expected '" + symbol + "', found " + token.shown());
        }
    }

    private boolean acceptSymbol(String symbol) {
        if (peek().kind() == Kind.SYMBOL && peek().text().equals(symbol)) {
            next++;
            return true;
        }
        return false;
    }

    private FclException error(Token at, String problem) {
        return new FclException(source, at.line(), at.column(), problem);
    }
}
