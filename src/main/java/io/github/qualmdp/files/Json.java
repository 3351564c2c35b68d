package io.github.qualmdp.files;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.StreamReadFeature;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonSerializer;
import com.fasterxml.jackson.databind.MapperFeature;
import com.fasterxml.jackson.databind.ObjectReader;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.SerializerProvider;
import com.fasterxml.jackson.databind.cfg.CoercionAction;
import com.fasterxml.jackson.databind.cfg.CoercionInputShape;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.module.SimpleModule;
import com.fasterxml.jackson.databind.type.LogicalType;

import java.io.IOException;

/**
 * The one configured Jackson mapper of qualmdp, and the few views of it that a use needs. Every
 * JSON file and document qualmdp writes or reads goes through here, so their layout is set once:
 * indented by Jackson's default pretty printer (two spaces, {@code "name" : value}), numbers as
 * Jackson writes a {@code double}, a binding ignoring members it does not know (a newer version's
 * record still reads).
 *
 * <ul>
 * <li>{@link #MAPPER}: the files qualmdp writes and reads back ({@code model.json},
 *     {@code qtree.json}, {@code diagnostics.json}, {@code run.json}, the in-progress marker);</li>
 * <li>{@link #strictTrees()} and {@link #strictPrimitives()}: readers of the same mapper that refuse
 *     a member named twice, or a {@code null} for a primitive;</li>
 * <li>{@link #STANDARD_OUTPUT}: {@code --json}'s documents, strict JSON: a number that is not finite
 *     (a score without a spread) is {@code null};</li>
 * <li>{@link #HAND_EDITED}: files a person writes (scenarios), read strictly: no unknown member, no
 *     text after the document, no member named twice, no number or boolean taken for a string, no
 *     float for an integer.</li>
 * </ul>
 */
public final class Json {
    /** The mapper: indented output, unknown members ignored when binding. */
    public static final JsonMapper MAPPER = JsonMapper.builder()
            .enable(SerializationFeature.INDENT_OUTPUT)
            .disable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
            .build();

    /** {@link #MAPPER} writing numbers that are not finite as {@code null}: strict JSON for standard output. */
    public static final JsonMapper STANDARD_OUTPUT = MAPPER.rebuild()
            .addModule(new SimpleModule("finite-or-null")
                    .addSerializer(Double.class, new FiniteOrNull())
                    .addSerializer(double.class, new FiniteOrNull()))
            .build();

    /** {@link #MAPPER} set to refuse what a hand-edited file gets wrong rather than guess. */
    public static final JsonMapper HAND_EDITED = handEdited();

    private Json() {
    }

    /** A reader of JSON trees that refuses a member named twice in one object. */
    public static ObjectReader strictTrees() {
        return MAPPER.reader().with(StreamReadFeature.STRICT_DUPLICATE_DETECTION);
    }

    /** A reader binding {@code type} that refuses {@code null} for a primitive member. */
    public static ObjectReader strictPrimitives(Class<?> type) {
        return MAPPER.readerFor(type).with(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES);
    }

    private static JsonMapper handEdited() {
        JsonMapper m = MAPPER.rebuild()
                .enable(DeserializationFeature.FAIL_ON_UNKNOWN_PROPERTIES)
                .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
                .enable(DeserializationFeature.FAIL_ON_NULL_FOR_PRIMITIVES)
                .disable(DeserializationFeature.ACCEPT_FLOAT_AS_INT)
                .disable(MapperFeature.ALLOW_COERCION_OF_SCALARS)
                .enable(StreamReadFeature.STRICT_DUPLICATE_DETECTION)
                .build();
        // "name": 42 is not a name: no number or boolean becomes a string
        m.coercionConfigFor(LogicalType.Textual)
                .setCoercion(CoercionInputShape.Integer, CoercionAction.Fail)
                .setCoercion(CoercionInputShape.Float, CoercionAction.Fail)
                .setCoercion(CoercionInputShape.Boolean, CoercionAction.Fail);
        return m;
    }

    /** Writes a number that is not finite (a score without a spread, NaN) as {@code null}. */
    private static final class FiniteOrNull extends JsonSerializer<Double> {
        @Override
        public void serialize(Double v, JsonGenerator g, SerializerProvider p) throws IOException {
            if (v == null || !Double.isFinite(v)) {
                g.writeNull();
            } else {
                g.writeNumber(v);
            }
        }
    }
}
