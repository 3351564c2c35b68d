package io.github.qualmdp.scenario;

import java.math.BigDecimal;
import java.math.MathContext;
import java.math.RoundingMode;
import java.util.List;

import com.fasterxml.jackson.core.io.JsonStringEncoder;

/**
 * Writes a {@link Scenario} as a scenario file in the layout of the bundled ones (one field a
 * line, one region or obstacle a line), every field explicit, so that {@link Scenarios#load}
 * reads back an equal scenario. Numbers are in their shortest form that reads back as the same
 * double ({@code 0.15}, not {@code 0.15000000000000002}; integers without a fraction).
 */
public final class ScenarioWriter {
    private ScenarioWriter() {
    }

    /**
     * The scenario's digest: the SHA-256 of its canonical JSON ({@link #json}, the file as qualmdp
     * writes it), not of a record's {@code toString()}, so that renaming a Java field changes no
     * digest, no model's provenance and no oracle cache.
     */
    public static String digest(Scenario s) {
        return io.github.qualmdp.files.Hashes.sha256(json(s));
    }

    /** The scenario file's JSON text, ending with a newline. */
    public static String json(Scenario s) {
        StringBuilder b = new StringBuilder("{\n");
        b.append("  \"name\": ").append(string(s.name())).append(",\n");
        b.append("  \"description\": ").append(string(s.description())).append(",\n");
        Area a = s.area();
        b.append("  \"area\": {\"xMin\": ").append(number(a.xMin())).append(", \"xMax\": ").append(number(a.xMax()))
                .append(", \"yMin\": ").append(number(a.yMin())).append(", \"yMax\": ").append(number(a.yMax()))
                .append("},\n");
        b.append("  \"step\": ").append(number(s.step())).append(",\n");
        b.append("  \"noise\": {\"slip\": ").append(number(s.noise().slip())).append(", \"sigma\": ")
                .append(number(s.noise().sigma())).append("},\n");
        b.append("  \"start\": {\"x\": ").append(number(s.start().x())).append(", \"y\": ")
                .append(number(s.start().y())).append("},\n");
        b.append("  \"defaultReward\": ").append(number(s.defaultReward())).append(",\n");
        b.append("  \"regions\": ");
        list(b, s.regions().stream().map(r -> "{\"name\": " + string(r.name()) + ", " + shape(r.shape())
                + ", \"reward\": " + number(r.reward()) + "}").toList());
        b.append(",\n  \"obstacles\": ");
        list(b, s.obstacles().stream().map(o -> "{" + shape(o) + "}").toList());
        b.append(",\n");
        b.append("  \"boundSensors\": ").append(s.boundSensors()).append(",\n");
        b.append("  \"discount\": ").append(number(s.discount())).append(",\n");
        Exploration e = s.exploration();
        b.append("  \"exploration\": {\"transitions\": ").append(e.transitions()).append(", \"episodeLength\": ")
                .append(e.episodeLength()).append(", \"seed\": ").append(e.seed()).append("}\n");
        return b.append("}\n").toString();
    }

    private static void list(StringBuilder b, List<String> items) {
        if (items.isEmpty()) {
            b.append("[]");
            return;
        }
        b.append("[\n");
        for (int i = 0; i < items.size(); i++) {
            b.append("    ").append(items.get(i)).append(i + 1 < items.size() ? ",\n" : "\n");
        }
        b.append("  ]");
    }

    private static String shape(Shape s) {
        if (s instanceof Rect r) {
            return "\"shape\": \"rect\", \"xMin\": " + number(r.xMin()) + ", \"xMax\": " + number(r.xMax())
                    + ", \"yMin\": " + number(r.yMin()) + ", \"yMax\": " + number(r.yMax());
        }
        Circle c = (Circle) s;
        return "\"shape\": \"circle\", \"cx\": " + number(c.cx()) + ", \"cy\": " + number(c.cy()) + ", \"r\": "
                + number(c.r());
    }

    private static String string(String s) {
        return "\"" + new String(JsonStringEncoder.getInstance().quoteAsString(s)) + "\"";
    }

    /**
     * {@code v} as a JSON number with the fewest significant digits that parse back to {@code v}:
     * plain decimal notation unless that would be longer than 24 characters; {@code -0.0} for
     * negative zero.
     *
     * @throws IllegalArgumentException for NaN and infinities, which JSON cannot hold
     */
    public static String number(double v) {
        if (!Double.isFinite(v)) {
            throw new IllegalArgumentException("cannot write " + v + " as a JSON number");
        }
        if (v == 0) {
            return 1 / v < 0 ? "-0.0" : "0";
        }
        BigDecimal exact = new BigDecimal(v);
        for (int p = 1; p <= 17; p++) {
            BigDecimal d = exact.round(new MathContext(p, RoundingMode.HALF_EVEN));
            if (d.doubleValue() == v) {
                d = d.stripTrailingZeros();
                String plain = d.toPlainString();
                return plain.length() <= 24 ? plain : d.toString();
            }
        }
        throw new AssertionError("17 significant digits always round-trip: " + v);
    }
}
