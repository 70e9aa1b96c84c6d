// SPDX-License-Identifier: GPL-3.0-or-later
package org.glovearm.client.control.fuzzy;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The engine against scikit-fuzzy 0.5.0: golden tables made by tools/fuzzy/regenerate.sh over a
 * grid that runs 10% past each end of every input universe. No Python at test time.
 */
class FuzzyOracleTest {
    private static final double TOLERANCE_DEG = 0.01;

    @ParameterizedTest
    @CsvSource({
        "/org/glovearm/client/control/default.fcl, default-golden.csv, 10000",
        "coupled.fcl, coupled-golden.csv, 6000"
    })
    void matchesScikitFuzzyOverTheWholeGrid(String fcl, String golden, int minRows) throws Exception {
        FuzzySystem system = Fcl.parse(fcl, read(fcl));
        List<String[]> rows = rows(golden);
        assertTrue(rows.size() >= minRows, golden + " has only " + rows.size() + " rows");
        int inputs = system.inputs().size();
        double worst = 0;
        int noneRows = 0;
        double[] crisp = new double[system.outputs().size()];
        for (String[] row : rows) {
            double[] in = new double[inputs];
            for (int i = 0; i < inputs; i++) {
                in[i] = Double.parseDouble(row[i]);
            }
            system.evaluateInto(in, crisp);
            for (int o = 0; o < crisp.length; o++) {
                String expected = row[inputs + o];
                String where = golden + " at " + String.join(",", row);
                if (expected.equals("none")) {
                    noneRows++;
                    assertTrue(Double.isNaN(crisp[o]), "expected no rule fired " + where + ", got " + crisp[o]);
                } else {
                    double error = Math.abs(crisp[o] - Double.parseDouble(expected));
                    assertTrue(error <= TOLERANCE_DEG, "off by " + error + " deg " + where + ": " + crisp[o]);
                    worst = Math.max(worst, error);
                }
            }
        }
        if (golden.startsWith("coupled")) {
            assertTrue(noneRows > 0, "the coupled table should exercise 'no rule fired'");
        }
        System.out.printf("%s: %d rows, worst error %.2e deg%n", golden, rows.size(), worst);
    }

    @ParameterizedTest
    @CsvSource({"default-golden.csv", "coupled-golden.csv"})
    void goldenTablesCoverBeyondBothEndsOfEveryUniverse(String golden) throws Exception {
        String fcl = golden.startsWith("default") ? "/org/glovearm/client/control/default.fcl" : "coupled.fcl";
        FuzzySystem system = Fcl.parse(fcl, read(fcl));
        List<String[]> rows = rows(golden);
        for (int i = 0; i < system.inputs().size(); i++) {
            double min = Double.POSITIVE_INFINITY;
            double max = Double.NEGATIVE_INFINITY;
            for (String[] row : rows) {
                min = Math.min(min, Double.parseDouble(row[i]));
                max = Math.max(max, Double.parseDouble(row[i]));
            }
            LinguisticVariable input = system.inputs().get(i);
            assertTrue(min < input.min() && max > input.max(), input.name() + " grid " + min + ".." + max);
        }
        assertEquals(String.join(",", names(system)), header(golden));
    }

    private static List<String> names(FuzzySystem system) {
        List<String> names = new ArrayList<>();
        system.inputs().forEach(v -> names.add(v.name()));
        system.outputs().forEach(v -> names.add(v.name()));
        return names;
    }

    private static String header(String golden) throws IOException {
        try (BufferedReader in = reader(golden)) {
            return in.readLine();
        }
    }

    private static List<String[]> rows(String golden) throws IOException {
        List<String[]> rows = new ArrayList<>();
        try (BufferedReader in = reader(golden)) {
            in.readLine();
            for (String line = in.readLine(); line != null; line = in.readLine()) {
                rows.add(line.split(","));
            }
        }
        return rows;
    }

    private static BufferedReader reader(String resource) {
        InputStream stream = Objects.requireNonNull(FuzzyOracleTest.class.getResourceAsStream(resource), resource);
        return new BufferedReader(new InputStreamReader(stream, StandardCharsets.UTF_8));
    }

    static String readQuietly(String resource) {
        try {
            return read(resource);
        } catch (IOException e) {
            throw new AssertionError("test resource " + resource + " unreadable", e);
        }
    }

    static String read(String resource) throws IOException {
        try (InputStream stream = Objects.requireNonNull(FuzzyOracleTest.class.getResourceAsStream(resource), resource)) {
            return new String(stream.readAllBytes(), StandardCharsets.UTF_8);
        }
    }
}
