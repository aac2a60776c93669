// A force model whose parameter values are read once instead of at every evaluation.
//
// ForceModel.addContribution asks getParameters(date) twice per evaluation (for the acceleration
// and for the mass derivative), and each call rebuilds the driver list and walks every driver's
// time-span map: 3.3 % of a replay's samples for the 10 x 10 field, Sun, Moon and SRP (JFR,
// reports/benchmarks.md). A replay estimates nothing, so each driver holds one value for the whole
// run; the wrapper keeps that array and reads it again if anyone changes a driver (observer), so
// the numbers are the model's own, bit for bit (tests/test_jvm_helpers.py).

import org.hipparchus.CalculusFieldElement;
import org.orekit.forces.ForceModel;
import org.orekit.forces.ForceModelModifier;
import org.orekit.propagation.FieldSpacecraftState;
import org.orekit.propagation.SpacecraftState;
import org.orekit.propagation.numerical.TimeDerivativesEquations;
import org.orekit.time.AbsoluteDate;
import org.orekit.utils.ParameterDriver;
import org.orekit.utils.ParameterObserver;
import org.orekit.utils.TimeSpanMap;

public final class DragvalFixedParameters implements ForceModelModifier {

    private final ForceModel model;
    private volatile double[] parameters;

    /** `model` itself when one of its drivers has several values over time (nothing to fix). */
    public static ForceModel wrap(ForceModel model) {
        for (ParameterDriver driver : model.getParametersDrivers()) {
            if (driver.getNbOfValues() != 1) {
                return model;
            }
        }
        return new DragvalFixedParameters(model);
    }

    private DragvalFixedParameters(ForceModel model) {
        this.model = model;
        this.parameters = model.getParameters(AbsoluteDate.ARBITRARY_EPOCH);
        final ParameterObserver reread = new ParameterObserver() {
            @Override
            public void valueChanged(double previousValue, ParameterDriver driver, AbsoluteDate date) {
                reread();
            }

            @Override
            public void valueSpanMapChanged(TimeSpanMap<Double> previous, ParameterDriver driver) {
                reread();
            }
        };
        for (ParameterDriver driver : model.getParametersDrivers()) {
            driver.addObserver(reread);
        }
    }

    private void reread() {
        for (ParameterDriver driver : model.getParametersDrivers()) {
            if (driver.getNbOfValues() != 1) {
                throw new IllegalStateException(driver.getName() + " now varies in time: build the force without "
                                                + "DragvalFixedParameters");
            }
        }
        parameters = model.getParameters(AbsoluteDate.ARBITRARY_EPOCH);
    }

    @Override
    public ForceModel getUnderlyingModel() {
        return model;
    }

    @Override
    public void addContribution(SpacecraftState s, TimeDerivativesEquations adder) {
        final double[] p = parameters;
        adder.addNonKeplerianAcceleration(model.acceleration(s, p));
        adder.addMassDerivative(model.getMassDerivative(s, p));
    }

    @Override
    public double getMassDerivative(SpacecraftState s, double[] p) {
        return model.getMassDerivative(s, p);
    }

    @Override
    public <T extends CalculusFieldElement<T>> T getMassDerivative(FieldSpacecraftState<T> s, T[] p) {
        return model.getMassDerivative(s, p);
    }
}
