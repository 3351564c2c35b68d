package io.github.qualmdp.cli;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * Seeds as the command line takes them: comma-separated items, each a number {@code N >= 0} or an
 * inclusive range {@code A-B} with {@code A <= B} ({@code 1-100}, {@code 1,5,9},
 * {@code 1-3,10,20-22}); in the order given, each seed once, at most {@value #MAX} in all.
 */
record SeedList(String spec, List<Long> seeds) {
    /** The most seeds one list may hold. */
    static final int MAX = 100_000;

    SeedList {
        seeds = List.copyOf(seeds);
    }

    /**
     * Parses {@code spec}.
     *
     * @throws IllegalArgumentException naming the item that is not a seed or a range, a reversed
     *                                  range, a seed given twice or a list longer than {@value #MAX}
     */
    static SeedList parse(String spec) {
        if (spec == null || spec.isBlank()) {
            throw new IllegalArgumentException("expected seeds such as 1-100 or 1,5,9, got an empty list");
        }
        List<Long> out = new ArrayList<>();
        Set<Long> seen = new HashSet<>();
        for (String raw : spec.split(",", -1)) {
            String item = raw.strip();
            long lo;
            long hi;
            int dash = item.indexOf('-');
            try {
                if (dash < 0) {
                    lo = Long.parseLong(item);
                    hi = lo;
                } else {
                    lo = Long.parseLong(item.substring(0, dash).strip());
                    hi = Long.parseLong(item.substring(dash + 1).strip());
                }
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("'" + item + "' is neither a seed (a number >= 0) nor a range A-B"
                        + " (in '" + spec + "')");
            }
            if (lo < 0 || hi < 0) {
                throw new IllegalArgumentException("'" + item + "': seeds are numbers >= 0 (in '" + spec + "')");
            }
            if (lo > hi) {
                throw new IllegalArgumentException("'" + item + "': a range A-B needs A <= B (in '" + spec + "')");
            }
            if (hi - lo >= MAX || out.size() + (hi - lo + 1) > MAX) {
                throw new IllegalArgumentException("'" + spec + "' holds more than " + MAX + " seeds");
            }
            for (long s = lo; s <= hi; s++) {
                if (!seen.add(s)) {
                    throw new IllegalArgumentException("seed " + s + " is given twice (in '" + spec + "')");
                }
                out.add(s);
            }
        }
        return new SeedList(spec, out);
    }

    @Override
    public String toString() {
        return spec;
    }

    /** Picocli's converter: a bad list is a usage error (exit status 2) with the parser's message. */
    static final class Converter implements ITypeConverter<SeedList> {
        @Override
        public SeedList convert(String value) {
            try {
                return parse(value);
            } catch (IllegalArgumentException e) {
                throw new TypeConversionException(e.getMessage());
            }
        }
    }
}
