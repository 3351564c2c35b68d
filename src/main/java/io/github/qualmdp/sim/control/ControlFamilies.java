package io.github.qualmdp.sim.control;

import java.util.Arrays;
import java.util.List;
import java.util.function.LongFunction;

/**
 * The control-task families, by name: {@code pendulum} ({@link Pendulum}), {@code mountain-car}
 * ({@link MountainCar}), {@code double-integrator} ({@link DoubleIntegrator}) and
 * {@code cart-pole} ({@link CartPole}). A family and a seed give one system: every parameter is
 * drawn from {@code new SplittableRandom(seed)} in a fixed order, within the ranges each family's
 * {@code Constants.draw} documents.
 */
public enum ControlFamilies {
    /** Pendulum swing-up with a motor weaker than gravity. */
    PENDULUM(Pendulum.FAMILY, Pendulum::of),
    /** An under-powered car that must rock to reach a goal up a hill; the goal is terminal. */
    MOUNTAIN_CAR(MountainCar.FAMILY, MountainCar::of),
    /** A puck with friction to bring to rest at a target. */
    DOUBLE_INTEGRATOR(DoubleIntegrator.FAMILY, DoubleIntegrator::of),
    /** Keeping a pole up on a cart, from near upright. */
    CART_POLE(CartPole.FAMILY, CartPole::of);

    private final String family;
    private final LongFunction<ControlSystem> maker;

    ControlFamilies(String family, LongFunction<ControlSystem> maker) {
        this.family = family;
        this.maker = maker;
    }

    /** The family's name, as {@link ControlSystem#name()} begins. */
    public String family() {
        return family;
    }

    /** The system of this family drawn from {@code seed}. */
    public ControlSystem create(long seed) {
        return maker.apply(seed);
    }

    /** The family named {@code family}; an unknown name fails naming the known ones. */
    public static ControlFamilies of(String family) {
        for (ControlFamilies f : values()) {
            if (f.family.equals(family)) {
                return f;
            }
        }
        throw new IllegalArgumentException("unknown control family '" + family + "'; known: " + names());
    }

    /** The system of {@code family} drawn from {@code seed}. */
    public static ControlSystem system(String family, long seed) {
        return of(family).create(seed);
    }

    /** The family names, in declaration order. */
    public static List<String> names() {
        return Arrays.stream(values()).map(ControlFamilies::family).toList();
    }
}
