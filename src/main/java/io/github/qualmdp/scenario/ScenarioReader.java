package io.github.qualmdp.scenario;

import io.github.qualmdp.files.InvalidInputException;
import io.github.qualmdp.files.Json;

import java.io.IOException;
import java.io.InputStream;
import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;
import java.util.stream.Collectors;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.exc.StreamReadException;
import com.fasterxml.jackson.databind.JsonMappingException;
import com.fasterxml.jackson.databind.ObjectReader;
import com.fasterxml.jackson.databind.exc.MismatchedInputException;
import com.fasterxml.jackson.databind.exc.UnrecognizedPropertyException;

/**
 * Reads a scenario file with Jackson into plain JSON records (unknown fields, duplicate keys,
 * wrong types and trailing content are errors), then builds the validated {@link Scenario}.
 * Every problem becomes one {@link InvalidInputException} line naming the source and the field
 * ({@code regions[1].reward}); JSON errors also name the line and column.
 */
final class ScenarioReader {
    private static final ObjectReader READER = Json.HAND_EDITED.readerFor(ScenarioJson.class);

    /** The largest scenario file read, in bytes. */
    static final int MAX_BYTES = 16 << 20;

    private final String source;

    private ScenarioReader(String source) {
        this.source = source;
    }

    /** Reads and validates; {@code source} names the input in messages, {@code baseName} is the default name. */
    static Scenario read(InputStream in, String source, String baseName) {
        ScenarioJson json;
        try {
            byte[] bytes = in.readNBytes(MAX_BYTES + 1);
            if (bytes.length > MAX_BYTES) {
                throw new InvalidInputException(source + ": larger than " + (MAX_BYTES >> 20)
                        + " MiB: not a scenario file");
            }
            refuseNulls(bytes, source);
            json = READER.readValue(bytes);
        } catch (JsonProcessingException e) {
            throw jsonError(source, e);
        } catch (IOException e) {
            throw new InvalidInputException(source + ": cannot read: " + e.getMessage(), e);
        }
        if (json == null) {
            throw new InvalidInputException(source + ": expected a JSON object, found null");
        }
        return new ScenarioReader(source).build(json, baseName);
    }

    /**
     * Refuses {@code "field": null}: a field left out takes its default, a null one is a mistake
     * (Jackson binds both to null, so this pass looks at the tokens).
     */
    private static void refuseNulls(byte[] bytes, String source) throws IOException {
        try (JsonParser p = READER.createParser(bytes)) {
            try {
                for (JsonToken t; (t = p.nextToken()) != null; ) {
                    if (t == JsonToken.VALUE_NULL && p.getParsingContext().inObject()) {
                        JsonLocation at = p.currentTokenLocation();
                        String field = p.getParsingContext().pathAsPointer().toString().substring(1).replace('/', '.');
                        throw new InvalidInputException(source + ":" + at.getLineNr() + ":" + at.getColumnNr()
                                + ": field '" + field + "' is null; give a value or leave the field out for its default");
                    }
                }
            } catch (com.fasterxml.jackson.core.exc.StreamConstraintsException e) {
                JsonLocation at = p.currentLocation();
                throw new InvalidInputException(source + ":" + at.getLineNr() + ":" + at.getColumnNr() + ": "
                        + io.github.qualmdp.files.Quote.jsonLimit(e.getOriginalMessage()), e);
            }
        }
    }


    private Scenario build(ScenarioJson j, String baseName) {
        if (j.area() == null) {
            throw fail("area", "missing (required: {\"xMin\", \"xMax\", \"yMin\", \"yMax\"})");
        }
        AreaJson aj = j.area();
        Area area = at("area", () -> new Area(req(aj.xMin(), "area.xMin"), req(aj.xMax(), "area.xMax"),
                req(aj.yMin(), "area.yMin"), req(aj.yMax(), "area.yMax")));
        double step = j.step() == null ? Scenario.DEFAULT_STEP : j.step();
        NoiseJson nj = j.noise();
        Noise noise = nj == null ? Noise.defaults() : at("noise", () -> new Noise(
                nj.slip() == null ? Noise.DEFAULT_SLIP : nj.slip(),
                nj.sigma() == null ? Noise.DEFAULT_SIGMA : nj.sigma()));
        PointJson pj = j.start();
        Point start = pj == null ? at("step", () -> Scenario.defaultStart(area, step))
                : at("start", () -> new Point(req(pj.x(), "start.x"), req(pj.y(), "start.y")));
        List<Region> regions = new ArrayList<>();
        List<ShapeJson> rjs = j.regions() == null ? List.of() : j.regions();
        for (int i = 0; i < rjs.size(); i++) {
            String field = "regions[" + i + "]";
            ShapeJson r = rjs.get(i);
            if (r == null) {
                throw fail(field, "is null, expected an object");
            }
            Shape shape = shape(r, field);
            double reward = req(r.reward(), field + ".reward");
            String name = r.name() == null ? "region" + (i + 1) : r.name();
            regions.add(at(field, () -> new Region(name, shape, reward)));
        }
        List<Shape> obstacles = new ArrayList<>();
        List<ShapeJson> ojs = j.obstacles() == null ? List.of() : j.obstacles();
        for (int i = 0; i < ojs.size(); i++) {
            String field = "obstacles[" + i + "]";
            ShapeJson o = ojs.get(i);
            if (o == null) {
                throw fail(field, "is null, expected an object");
            }
            if (o.reward() != null) {
                throw fail(field + ".reward", "unknown field: an obstacle has no reward (it is not a state)");
            }
            if (o.name() != null) {
                throw fail(field + ".name", "unknown field: obstacles have no name");
            }
            obstacles.add(shape(o, field));
        }
        ExplorationJson ej = j.exploration();
        Exploration exploration = ej == null ? Exploration.defaults() : at("exploration", () -> new Exploration(
                ej.transitions() == null ? Exploration.DEFAULT_TRANSITIONS : ej.transitions(),
                ej.episodeLength() == null ? Exploration.DEFAULT_EPISODE_LENGTH : ej.episodeLength(),
                ej.seed() == null ? Exploration.DEFAULT_SEED : ej.seed()));
        String name = j.name() == null ? baseName : j.name();
        if (name.isBlank()) {
            throw fail("name", "is blank");
        }
        return at(null, () -> new Scenario(name, j.description() == null ? "" : j.description(), area, step,
                noise, start, j.defaultReward() == null ? 0 : j.defaultReward(), regions, obstacles,
                j.boundSensors() == null || j.boundSensors(),
                j.discount() == null ? Scenario.DEFAULT_DISCOUNT : j.discount(), exploration));
    }

    private Shape shape(ShapeJson s, String field) {
        if (s.shape() == null) {
            throw fail(field + ".shape", "missing (required: \"rect\" or \"circle\")");
        }
        switch (s.shape()) {
            case "rect":
                if (s.cx() != null || s.cy() != null || s.r() != null) {
                    throw fail(field, "a rect takes xMin, xMax, yMin, yMax, not cx, cy, r");
                }
                return at(field, () -> new Rect(req(s.xMin(), field + ".xMin"), req(s.xMax(), field + ".xMax"),
                        req(s.yMin(), field + ".yMin"), req(s.yMax(), field + ".yMax")));
            case "circle":
                if (s.xMin() != null || s.xMax() != null || s.yMin() != null || s.yMax() != null) {
                    throw fail(field, "a circle takes cx, cy, r, not xMin, xMax, yMin, yMax");
                }
                return at(field, () -> new Circle(req(s.cx(), field + ".cx"), req(s.cy(), field + ".cy"),
                        req(s.r(), field + ".r")));
            default:
                throw fail(field + ".shape", "'" + s.shape() + "' is neither \"rect\" nor \"circle\"");
        }
    }

    private double req(Double v, String field) {
        if (v == null) {
            throw fail(field, "missing (required)");
        }
        return v;
    }

    private <T> T at(String field, Supplier<T> make) {
        try {
            return make.get();
        } catch (InvalidInputException e) {
            throw e;
        } catch (IllegalArgumentException | NullPointerException e) {
            throw field == null ? new InvalidInputException(source + ": " + e.getMessage(), e)
                    : new InvalidInputException(source + ": " + field + ": " + e.getMessage(), e);
        }
    }

    private InvalidInputException fail(String field, String message) {
        return new InvalidInputException(source + ": " + field + ": " + message);
    }

    private static InvalidInputException jsonError(String source, JsonProcessingException e) {
        JsonLocation loc = e.getLocation();
        String where = loc == null || loc.getLineNr() < 0 ? source
                : source + ":" + loc.getLineNr() + ":" + loc.getColumnNr();
        if (e instanceof UnrecognizedPropertyException u) {
            String field = path(u);
            Collection<Object> known = u.getKnownPropertyIds();
            String list = known == null ? "" : "; known fields here: " + known.stream().map(String::valueOf)
                    .sorted().collect(Collectors.joining(", "));
            return new InvalidInputException(where + ": unknown field '" + field + "'" + list, e);
        }
        if (e instanceof MismatchedInputException m) {
            String field = path(m);
            if (field.isEmpty()) {
                String msg = m.getOriginalMessage();
                if (msg != null && msg.contains("No content")) {
                    return new InvalidInputException(source + ": empty file, expected a JSON object", e);
                }
                if (msg != null && msg.toLowerCase(Locale.ROOT).contains("trailing")) {
                    return new InvalidInputException(where + ": content after the end of the JSON object", e);
                }
                return new InvalidInputException(where + ": expected a JSON object", e);
            }
            return new InvalidInputException(where + ": field '" + field + "': expected "
                    + expected(m.getTargetType()), e);
        }
        String field = e instanceof JsonMappingException jm ? path(jm) : "";
        Throwable syntax = e;
        while (syntax.getCause() instanceof JsonProcessingException c && syntax != c) {
            syntax = c;
        }
        if (syntax instanceof StreamReadException r) {
            JsonLocation at = r.getLocation();
            String w = at == null || at.getLineNr() < 0 ? where : source + ":" + at.getLineNr() + ":" + at.getColumnNr();
            return new InvalidInputException(w + ": malformed JSON" + (field.isEmpty() ? "" : " in field '" + field + "'")
                    + ": " + plain(r.getOriginalMessage()), e);
        }
        return new InvalidInputException(where + (field.isEmpty() ? "" : ": field '" + field + "'") + ": "
                + plain(e.getOriginalMessage()), e);
    }

    /**
     * Jackson's message in words for people who write JSON by hand: no advice to enable parser
     * features, NaN and Infinity named as what they are, one line of bounded length.
     */
    static String plain(String msg) {
        if (msg == null) {
            return "unreadable JSON";
        }
        String m = msg.replace('\r', ' ').replace('\n', ' ');
        java.util.regex.Matcher nonNumeric = java.util.regex.Pattern.compile("Non-standard token '([^']*)'").matcher(m);
        if (nonNumeric.find()) {
            return "'" + nonNumeric.group(1) + "' is not a number JSON allows; give a finite number";
        }
        if (m.contains("ALLOW_COMMENTS")) {
            return "a comment: JSON allows none";
        }
        m = m.replaceAll("\\([^()]*Feature[^()]*\\)", "");
        m = m.replaceAll(":?\\s*(?:\\(?(?:enable|set)\\s+`?(?:JsonReadFeature|JsonParser\\.Feature|StreamReadFeature)[^)]*\\)?)", "");
        m = m.replaceAll(";?\\s*\\(?(?:enable|set) [A-Za-z.`_]*Feature[^)]*\\)?", "");
        m = m.replaceAll("\\s+", " ").strip();
        if (m.length() > 300) {
            m = m.substring(0, 300) + "…";
        }
        return Scenario.printable(m);
    }

    private static String path(JsonMappingException e) {
        StringBuilder b = new StringBuilder();
        for (JsonMappingException.Reference r : e.getPath()) {
            if (r.getFieldName() != null) {
                if (b.length() > 0) {
                    b.append('.');
                }
                b.append(r.getFieldName());
            } else if (r.getIndex() >= 0) {
                b.append('[').append(r.getIndex()).append(']');
            }
        }
        return b.toString();
    }

    private static String expected(Class<?> type) {
        if (type == null) {
            return "another kind of value";
        }
        if (type == Double.class || type == double.class) {
            return "a number";
        }
        if (type == Integer.class || type == int.class || type == Long.class || type == long.class) {
            return "an integer";
        }
        if (type == Boolean.class || type == boolean.class) {
            return "true or false";
        }
        if (type == String.class) {
            return "a string";
        }
        if (List.class.isAssignableFrom(type)) {
            return "an array";
        }
        return "an object";
    }

    record ScenarioJson(String name, String description, AreaJson area, Double step, NoiseJson noise,
                        PointJson start, Double defaultReward, List<ShapeJson> regions, List<ShapeJson> obstacles,
                        Boolean boundSensors, Double discount, ExplorationJson exploration) {
    }

    record AreaJson(Double xMin, Double xMax, Double yMin, Double yMax) {
    }

    record NoiseJson(Double slip, Double sigma) {
    }

    record PointJson(Double x, Double y) {
    }

    record ShapeJson(String name, String shape, Double xMin, Double xMax, Double yMin, Double yMax, Double cx,
                     Double cy, Double r, Double reward) {
    }

    record ExplorationJson(Integer transitions, Integer episodeLength, Long seed) {
    }
}
